// TemplateActions: File → New from Template — a new sculpture made from a template. Today one:
// Tensegrity Prism… (TensegrityDialog; the prism is form-found, so it is self-stressed for its real
// holes). The new document is untitled and replaces the current one after the unsaved-changes
// prompt.
#pragma once

#include <QObject>

class QAction;
class QWidget;

namespace views {
class ViewLayout;
}

namespace app {

class DocumentFiles;

class TemplateActions : public QObject {
    Q_OBJECT
public:
    TemplateActions(DocumentFiles& files, views::ViewLayout& layout, QWidget* dialogParent,
                    QObject* parent = nullptr);

    QAction* tensegrityPrismAction() const { return prism_; }
    QList<QAction*> actions() const { return {prism_}; }

signals:
    void message(const QString& text);

private:
    void newPrism();

    DocumentFiles& files_;
    views::ViewLayout& layout_;
    QWidget* dialogParent_;
    QAction* prism_;
};

} // namespace app
