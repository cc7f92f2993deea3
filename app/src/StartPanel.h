// StartPanel: what an empty scene shows a newcomer — start from a template, open an example (as
// an untitled copy), the recent files, and the three mouse gestures of the views. It floats over
// the views while the document is empty and goes away with the first part (or "Draw your own").
#pragma once

#include <QFrame>

class QVBoxLayout;

namespace app {

class EditorSession;
class TemplateActions;

class StartPanel : public QFrame {
    Q_OBJECT
public:
    StartPanel(EditorSession& session, TemplateActions& templates, QWidget* views);

    /// The examples offered (resource paths, ":/examples/…").
    static QStringList examples();
    /// Opens an example as an untitled copy; false when the user kept unsaved changes.
    bool openExample(const QString& resourcePath);
    /// Shown when the document is empty and the user has not closed the panel.
    void follow();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void rebuildRecent();
    void place();

    EditorSession& session_;
    QWidget* views_;
    QVBoxLayout* recent_;
    bool dismissed_ = false;
};

} // namespace app
