// File menu behaviour (see DocumentFiles.h).
#include "DocumentFiles.h"

#include "model/Document.h"
#include "model/SculptFile.h"

#include <QAction>
#include <QCoreApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QSaveFile>
#include <QSettings>
#include <QStandardPaths>
#include <QStyle>
#include <QTimer>
#include <QUndoStack>
#include <QWidget>

namespace app {

namespace {

constexpr int kMaxRecent = 8;
const QString kRecentKey = QStringLiteral("files/recent");

// The model reports one problem per line; a status line or stderr wants one line.
QString oneLine(const QString& problems) {
    const QStringList lines = problems.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    if (lines.isEmpty())
        return QString();
    if (lines.size() == 1)
        return lines.front();
    return QObject::tr("%1 (and %n more problem(s))", nullptr, int(lines.size() - 1))
        .arg(lines.front());
}

} // namespace

DocumentFiles::DocumentFiles(model::Document& document, QWidget* dialogParent, QObject* parent)
    : QObject(parent), document_(document), dialogParent_(dialogParent) {
    QStyle* style = dialogParent->style();
    newAction_ = new QAction(style->standardIcon(QStyle::SP_FileIcon), tr("&New"), this);
    newAction_->setShortcut(QKeySequence::New);
    newAction_->setStatusTip(tr("Start an empty sculpture"));
    connect(newAction_, &QAction::triggered, this, &DocumentFiles::newDocument);

    openAction_ = new QAction(style->standardIcon(QStyle::SP_DialogOpenButton), tr("&Open…"), this);
    openAction_->setShortcut(QKeySequence::Open);
    openAction_->setStatusTip(tr("Open a sculpture file (.sculpt)"));
    connect(openAction_, &QAction::triggered, this, &DocumentFiles::openWithDialog);

    saveAction_ = new QAction(style->standardIcon(QStyle::SP_DialogSaveButton), tr("&Save"), this);
    saveAction_->setShortcut(QKeySequence::Save);
    saveAction_->setStatusTip(tr("Save the sculpture"));
    connect(saveAction_, &QAction::triggered, this, &DocumentFiles::save);

    saveAsAction_ = new QAction(tr("Save &As…"), this);
    // Ctrl+Shift+S on every platform (QKeySequence::SaveAs is empty on some desktops).
    saveAsAction_->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S)});
    saveAsAction_->setStatusTip(tr("Save the sculpture under a new name"));
    connect(saveAsAction_, &QAction::triggered, this, &DocumentFiles::saveAs);

    recentMenu_ = new QMenu(tr("Open &Recent"), dialogParent);
    rebuildRecentMenu();

    // Autosave: a while after the first unsaved change, the document goes to a recovery file.
    autosave_ = new QTimer(this);
    autosave_->setSingleShot(true);
    connect(autosave_, &QTimer::timeout, this, [this] { autosaveNow(); });
    connect(&document_.undoStack(), &QUndoStack::indexChanged, this, [this] {
        if (autosaveSeconds_ > 0 && !document_.undoStack().isClean() && !autosave_->isActive())
            autosave_->start(autosaveSeconds_ * 1000);
    });
    connect(&document_.undoStack(), &QUndoStack::cleanChanged, this, [this](bool clean) {
        if (clean) {
            autosave_->stop();
            discardRecovery();
        }
    });
    setAutosaveInterval(QSettings().value(QStringLiteral("files/autosaveSeconds"), 60).toInt());
}

DocumentFiles::~DocumentFiles() {
    discardRecovery();
}

void DocumentFiles::setAutosaveInterval(int seconds) {
    autosaveSeconds_ = std::max(0, seconds);
    // Applied at once: a pending autosave is re-timed, unsaved changes get one now that it is on.
    autosave_->stop();
    if (autosaveSeconds_ > 0 && !document_.undoStack().isClean())
        autosave_->start(autosaveSeconds_ * 1000);
}

bool DocumentFiles::autosavePending() const {
    return autosave_->isActive();
}
int DocumentFiles::autosaveRemainingMs() const {
    return autosave_->isActive() ? autosave_->remainingTime() : -1;
}

QString DocumentFiles::recoveryFile() const {
    const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) +
                        QStringLiteral("/recovery");
    return dir + QStringLiteral("/session-%1.sculpt").arg(QCoreApplication::applicationPid());
}

bool DocumentFiles::autosaveNow(QString* error) {
    const QString path = recoveryFile();
    if (!QDir().mkpath(QFileInfo(path).absolutePath())) {
        if (error)
            *error = tr("cannot create %1").arg(QFileInfo(path).absolutePath());
        return false;
    }
    // Beside it: which file the changes belong to, for the restore. Written first, and atomically,
    // so that a recovery file is never without its origin, even when the editor is killed
    // between the two (tst_stress_crash_consistency).
    QSaveFile origin(path + QStringLiteral(".origin"));
    if (origin.open(QIODevice::WriteOnly)) {
        origin.write(path_.toUtf8());
        origin.commit();
    }
    QString problem;
    if (!model::SculptFile::writeFile(path, document_.data(), &problem)) {
        if (error)
            *error = problem;
        return false;
    }
    return true;
}

void DocumentFiles::discardRecovery() {
    const QString path = recoveryFile();
    QFile::remove(path);
    QFile::remove(path + QStringLiteral(".origin"));
}

QStringList DocumentFiles::leftoverRecoveryFiles() {
    const QDir dir(QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) +
                   QStringLiteral("/recovery"));
    QStringList files;
    const QString mine =
        QStringLiteral("session-%1.sculpt").arg(QCoreApplication::applicationPid());
    for (const QFileInfo& info :
         dir.entryInfoList({QStringLiteral("session-*.sculpt")}, QDir::Files, QDir::Time)) {
        // Skip this session's file and those of editors still running.
        const QString pid = info.completeBaseName().mid(int(qstrlen("session-")));
        if (info.fileName() == mine || QFileInfo::exists(QStringLiteral("/proc/") + pid))
            continue;
        files << info.absoluteFilePath();
    }
    return files;
}

bool DocumentFiles::restoreRecovery(const QString& recoveryPath, QString* error) {
    QString problems;
    if (!document_.load(recoveryPath, &problems)) {
        *error = tr("cannot restore '%1': %2").arg(recoveryPath, oneLine(problems));
        return false;
    }
    QFile origin(recoveryPath + QStringLiteral(".origin"));
    const QString original =
        origin.open(QIODevice::ReadOnly) ? QString::fromUtf8(origin.readAll()) : QString();
    setCurrentPath(original);
    document_.undoStack().resetClean(); // restored changes are unsaved until the user saves
    QFile::remove(recoveryPath);
    QFile::remove(recoveryPath + QStringLiteral(".origin"));
    autosaveNow(); // this session now keeps them safe
    emit opened();
    return true;
}

void DocumentFiles::offerRecovery() {
    const QStringList files = leftoverRecoveryFiles();
    if (files.isEmpty())
        return;
    const auto answer = QMessageBox::question(
        dialogParent_, tr("Recover Unsaved Work"),
        tr("StringSculpt ended without saving changes (%n recovery file(s) found).\n"
           "Restore the latest one?",
           nullptr, int(files.size())),
        QMessageBox::Yes | QMessageBox::No | QMessageBox::Discard, QMessageBox::Yes);
    if (answer == QMessageBox::Discard) {
        for (const QString& f : files) {
            QFile::remove(f);
            QFile::remove(f + QStringLiteral(".origin"));
        }
        return;
    }
    if (answer != QMessageBox::Yes)
        return;
    QString error;
    if (!restoreRecovery(files.front(), &error))
        QMessageBox::warning(dialogParent_, tr("Recover Unsaved Work"), error);
}

QString DocumentFiles::displayName() const {
    return path_.isEmpty() ? tr("Untitled") : QFileInfo(path_).fileName();
}

QStringList DocumentFiles::recentFiles() const {
    return QSettings().value(kRecentKey).toStringList();
}

QString DocumentFiles::lastFolder() const {
    const QString folder = QSettings().value(QStringLiteral("files/lastFolder")).toString();
    return !folder.isEmpty() && QFileInfo(folder).isDir() ? folder : QDir::homePath();
}

void DocumentFiles::rememberFolder(const QString& path) {
    const QFileInfo info(path);
    QSettings().setValue(QStringLiteral("files/lastFolder"),
                         info.isDir() ? info.absoluteFilePath() : info.absolutePath());
}

QString DocumentFiles::suggestedPath(const QString& suffix, const QString& untitled) const {
    if (path_.isEmpty())
        return QDir(lastFolder()).filePath(untitled + suffix);
    const QFileInfo info(path_);
    return info.dir().filePath(info.completeBaseName() + suffix);
}

bool DocumentFiles::openOrShow(const QString& path) {
    QString error;
    QString details;
    if (open(path, &error, &details))
        return true;
    QMessageBox box(QMessageBox::Warning, tr("Open Sculpture"), error, QMessageBox::Ok,
                    dialogParent_);
    if (!details.isEmpty())
        box.setDetailedText(details);
    box.exec();
    return false;
}

bool DocumentFiles::open(const QString& path, QString* error, QString* details) {
    const QFileInfo info(path);
    if (!info.exists()) {
        *error = tr("cannot open '%1': no such file").arg(path);
        return false;
    }
    if (!info.isReadable() || info.isDir()) {
        *error = tr("cannot open '%1': %2")
                     .arg(path, info.isDir() ? tr("it is a folder") : tr("permission denied"));
        return false;
    }
    QString problems;
    if (!document_.load(path, &problems)) {
        // A person wants to know what is wrong in one sentence; the parser's list is the details
        // (the CLI prints the list itself).
        *error = tr("“%1” is not a StringSculpt sculpture, or it is damaged.").arg(info.fileName());
        if (details)
            *details = problems;
        return false;
    }
    rememberFolder(info.absoluteFilePath());
    setCurrentPath(info.absoluteFilePath());
    addRecent(info.absoluteFilePath());
    emit opened();
    return true;
}

bool DocumentFiles::saveTo(const QString& path, QString* error) {
    // One backup of the previous version, beside it (the save itself is atomic). The copy goes to
    // a temporary name first, so a copy that fails (disk full) never costs the older backup.
    if (QFileInfo::exists(path)) {
        const QString backup = path + QStringLiteral(".bak");
        const QString partial = backup + QStringLiteral(".part");
        QFile::remove(partial);
        if (QFile::copy(path, partial)) {
            QFile::remove(backup);
            QFile::rename(partial, backup);
        } else {
            QFile::remove(partial);
        }
    }
    QString problem;
    if (!document_.save(path, &problem)) {
        // The model's message starts with the path; say it once.
        problem = oneLine(problem);
        if (problem.startsWith(path + QStringLiteral(": ")))
            problem = problem.mid(path.size() + 2);
        *error = tr("cannot save '%1': %2").arg(path, problem);
        return false;
    }
    setCurrentPath(QFileInfo(path).absoluteFilePath());
    addRecent(QFileInfo(path).absoluteFilePath());
    rememberFolder(path);
    return true;
}

bool DocumentFiles::maybeSave() {
    if (document_.undoStack().isClean())
        return true;
    const auto answer = QMessageBox::warning(
        dialogParent_, tr("Unsaved Changes"),
        tr("“%1” has changes that are not saved.\nSave them before going on?").arg(displayName()),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save)
        return save();
    if (answer == QMessageBox::Discard) {
        discardRecovery();
        return true;
    }
    return false;
}

void DocumentFiles::newDocument() {
    newFromData(model::DocumentData{});
}

bool DocumentFiles::newFromData(const model::DocumentData& data) {
    if (!maybeSave())
        return false;
    document_.reset(data);
    setCurrentPath(QString());
    return true;
}

void DocumentFiles::openWithDialog() {
    if (!maybeSave())
        return;
    const QString path =
        QFileDialog::getOpenFileName(dialogParent_, tr("Open Sculpture"), lastFolder(),
                                     tr("Sculptures (*.sculpt);;All files (*)"));
    if (!path.isEmpty())
        openOrShow(path);
}

bool DocumentFiles::save() {
    if (path_.isEmpty())
        return saveAs();
    QString error;
    if (!saveTo(path_, &error)) {
        QMessageBox::warning(dialogParent_, tr("Save Sculpture"),
                             error + tr("\nThe file on disk was left as it was."));
        return false;
    }
    return true;
}

bool DocumentFiles::saveAs() {
    const QString start =
        path_.isEmpty() ? QDir(lastFolder()).filePath(QStringLiteral("untitled.sculpt")) : path_;
    QString path = QFileDialog::getSaveFileName(dialogParent_, tr("Save Sculpture As"), start,
                                                tr("Sculptures (*.sculpt)"));
    if (path.isEmpty())
        return false;
    if (!path.endsWith(QStringLiteral(".sculpt"), Qt::CaseInsensitive))
        path += QStringLiteral(".sculpt");
    QString error;
    if (!saveTo(path, &error)) {
        QMessageBox::warning(dialogParent_, tr("Save Sculpture"), error);
        return false;
    }
    return true;
}

void DocumentFiles::addRecent(const QString& path) {
    QSettings settings;
    QStringList files = settings.value(kRecentKey).toStringList();
    files.removeAll(path);
    files.prepend(path);
    while (files.size() > kMaxRecent)
        files.removeLast();
    settings.setValue(kRecentKey, files);
    rebuildRecentMenu();
}

void DocumentFiles::rebuildRecentMenu() {
    recentMenu_->clear();
    const QStringList files = recentFiles();
    for (int i = 0; i < files.size(); ++i) {
        const QString path = files[i];
        QAction* action = recentMenu_->addAction(
            QStringLiteral("&%1 %2").arg(i + 1).arg(QFileInfo(path).fileName()));
        action->setStatusTip(path);
        connect(action, &QAction::triggered, this, [this, path] {
            if (maybeSave())
                openOrShow(path);
        });
    }
    if (files.isEmpty()) {
        recentMenu_->addAction(tr("No recent files"))->setEnabled(false);
    } else {
        recentMenu_->addSeparator();
        connect(recentMenu_->addAction(tr("&Clear List")), &QAction::triggered, this, [this] {
            QSettings().remove(kRecentKey);
            rebuildRecentMenu();
        });
    }
}

void DocumentFiles::setCurrentPath(const QString& path) {
    path_ = path;
    emit currentPathChanged(path);
}

} // namespace app
