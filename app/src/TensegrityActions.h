// TensegrityActions: the prestress actions of the editor — File → New from Template → Tensegrity
// Prism… and Physics → Find Form (Ctrl+Alt+F). Find Form shows the motion (the parts glide to the
// found form in the views, through pose overrides) and then applies it as one undo step; where no
// form is near it says why and changes nothing. The main window puts the actions in its menus.
#pragma once

#include <QObject>

class QAction;
class QVariantAnimation;
class QWidget;

namespace model {
class Document;
}
namespace views {
class ViewLayout;
}

namespace app {

class DocumentFiles;

class TensegrityActions : public QObject {
    Q_OBJECT
public:
    TensegrityActions(model::Document& document, views::ViewLayout& layout, DocumentFiles& files,
                      QWidget* dialogParent, QObject* parent = nullptr);

    QAction* newPrismAction() const { return newPrism_; }
    QAction* findFormAction() const { return findForm_; }

    /// Finds the form and animates it over `milliseconds` (0: at once) before applying it. Returns
    /// false (and says why in the status) when there is no form nearby.
    bool findForm(int milliseconds = 700);
    /// The last message (what Find Form did, or why it changed nothing).
    QString lastMessage() const { return message_; }

signals:
    void message(const QString& text);

private:
    void newPrism();

    model::Document& document_;
    views::ViewLayout& layout_;
    DocumentFiles& files_;
    QWidget* dialogParent_;
    QAction* newPrism_;
    QAction* findForm_;
    QVariantAnimation* animation_ = nullptr;
    QString message_;
};

} // namespace app
