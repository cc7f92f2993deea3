// DocumentFiles: the File menu's behaviour for one document — New, Open, Save, Save As, Recent
// files, drag-and-drop opening, and the unsaved-changes prompt that guards every way of losing
// work. The main window owns one and wires its actions; the document never knows about it.
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>

class QAction;
class QMenu;
class QTimer;
class QWidget;

namespace model {
class Document;
struct DocumentData;
} // namespace model

namespace app {

class DocumentFiles : public QObject {
    Q_OBJECT
public:
    DocumentFiles(model::Document& document, QWidget* dialogParent, QObject* parent = nullptr);
    ~DocumentFiles() override;

    QAction* newAction() const { return newAction_; }
    QAction* openAction() const { return openAction_; }
    QAction* saveAction() const { return saveAction_; }
    QAction* saveAsAction() const { return saveAsAction_; }
    QMenu* recentMenu() const { return recentMenu_; }

    /// Loads `path`; on failure the document is unchanged and *error says why in one sentence
    /// ("x.sculpt is not a StringSculpt sculpture, or it is damaged."); *details, when given, gets
    /// the precise problems, one per line (the Details of the message box).
    bool open(const QString& path, QString* error, QString* details = nullptr);
    /// Opens `path`, or shows why it cannot (one sentence, the problems behind Details).
    bool openOrShow(const QString& path);
    /// Saves to `path` (and makes it current); false with a one-line reason on failure.
    bool saveTo(const QString& path, QString* error);
    /// Asks what to do with unsaved changes; true when it is fine to go on (saved or discarded).
    bool maybeSave();
    /// A new, untitled document holding `data` (File → New from Template); false when the user
    /// kept the unsaved changes of the current one.
    bool newFromData(const model::DocumentData& data);

    QString currentPath() const { return path_; }
    /// The folder the file dialogs start in: the last one a file was opened from or saved to
    /// (remembered between sessions), else the home folder.
    QString lastFolder() const;
    /// Remembers the folder of `path` as the last one used (import and export dialogs call it).
    void rememberFolder(const QString& path);
    /// Where an export of this document goes by default: beside it, named after it, with
    /// `suffix` (".obj", ".png", "-buildsheet"); for an untitled one `untitled` + suffix in the
    /// last folder.
    QString suggestedPath(const QString& suffix,
                          const QString& untitled = QStringLiteral("sculpture")) const;

    // --- Autosave and recovery -------------------------------------------------------------------
    /// Seconds of unsaved changes before the document is written to a recovery file (0: off).
    void setAutosaveInterval(int seconds);
    int autosaveInterval() const { return autosaveSeconds_; }
    /// An autosave is scheduled (unsaved changes, autosave on); ms until it fires, -1 when none.
    bool autosavePending() const;
    int autosaveRemainingMs() const;
    /// Writes the recovery file now (normally the timer does); false with a reason.
    bool autosaveNow(QString* error = nullptr);
    /// Where this session's recovery file goes; removed after a clean save, a discard or a close.
    QString recoveryFile() const;
    /// Recovery files left by sessions that ended without saving (crashes), newest first.
    static QStringList leftoverRecoveryFiles();
    /// Loads a recovery file as unsaved changes to the document it came from.
    bool restoreRecovery(const QString& recoveryPath, QString* error);
    /// Offers the leftover recovery files to the user (at start-up).
    void offerRecovery();
    /// Removes this session's recovery file (clean save, discard, close).
    void discardRecovery();
    /// "name.sculpt" or "Untitled".
    QString displayName() const;
    QStringList recentFiles() const;

signals:
    void currentPathChanged(const QString& path);
    void opened();

private:
    void newDocument();
    void openWithDialog();
    bool save();
    bool saveAs();
    void addRecent(const QString& path);
    void rebuildRecentMenu();
    void setCurrentPath(const QString& path);

    model::Document& document_;
    QWidget* dialogParent_;
    QString path_;
    QAction* newAction_;
    QAction* openAction_;
    QAction* saveAction_;
    QAction* saveAsAction_;
    QMenu* recentMenu_;
    QTimer* autosave_;
    int autosaveSeconds_ = 60;
};

} // namespace app
