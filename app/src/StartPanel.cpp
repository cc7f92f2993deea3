// The start panel of an empty scene (see StartPanel.h).
#include "StartPanel.h"

#include "DocumentFiles.h"
#include "TemplateActions.h"
#include "app/EditorSession.h"
#include "model/Document.h"
#include "model/SculptFile.h"

#include <QAction>
#include <QDir>
#include <QEvent>
#include <QFile>
#include <QFileInfo>
#include <QGridLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace app {

namespace {
// The examples a newcomer learns most from, in order, with a line on each.
struct Example {
    const char* file;
    const char* title;
    const char* line;
};
const Example kExamples[] = {
    {"stable_hanging_pair", "Hanging pair", "two hoops hung from hooks: the basics"},
    {"hyperboloid", "Hyperboloid", "a ruled surface from straight strings"},
    {"gabo_s", "After Gabo", "after Naum Gabo's string sculptures"},
    {"tensegrity_demo", "Tensegrity prism", "a tensegrity prism that stands by its strings"},
    {"cannot_hang_as_drawn", "Cannot hang as drawn",
     "an unstable design: the Physics panel says why and how to fix it"},
};
} // namespace

StartPanel::StartPanel(EditorSession& session, TemplateActions& templates, QWidget* views)
    : QFrame(views), session_(session), views_(views) {
    setObjectName(QStringLiteral("StartPanel"));
    setFrameShape(QFrame::StyledPanel);
    setAutoFillBackground(true);
    setStyleSheet(QStringLiteral("#StartPanel { background: palette(window); border-radius: 6px; "
                                 "border: 1px solid palette(mid); }"));
    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(18, 14, 18, 14);
    grid->setHorizontalSpacing(24);
    auto* title = new QLabel(tr("<h2>Start a string sculpture</h2>"), this);
    grid->addWidget(title, 0, 0, 1, 3);

    auto* start = new QVBoxLayout;
    start->addWidget(new QLabel(tr("<b>New</b>"), this));
    auto* empty = new QPushButton(tr("Draw your own (Paint: P)"), this);
    empty->setToolTip(tr("Close this panel and draw a hoop with the Paint tool"));
    connect(empty, &QPushButton::clicked, this, [this] {
        dismissed_ = true;
        hide();
    });
    start->addWidget(empty);
    for (QAction* action : templates.actions()) {
        auto* button = new QPushButton(action->text().remove(QLatin1Char('&')), this);
        button->setToolTip(action->statusTip());
        connect(button, &QPushButton::clicked, action, &QAction::trigger);
        start->addWidget(button);
    }
    start->addStretch(1);
    grid->addLayout(start, 1, 0);

    auto* examples = new QVBoxLayout;
    examples->addWidget(new QLabel(tr("<b>Open an example</b>"), this));
    for (const Example& example : kExamples) {
        const QString path =
            QStringLiteral(":/examples/%1.sculpt").arg(QLatin1String(example.file));
        if (!QFile::exists(path))
            continue;
        auto* button = new QPushButton(tr(example.title), this);
        button->setObjectName(QStringLiteral("Example ") + QLatin1String(example.file));
        button->setToolTip(tr(example.line));
        connect(button, &QPushButton::clicked, this, [this, path] { openExample(path); });
        examples->addWidget(button);
    }
    examples->addStretch(1);
    grid->addLayout(examples, 1, 1);

    recent_ = new QVBoxLayout;
    grid->addLayout(recent_, 1, 2);

    auto* gestures =
        new QLabel(tr("<b>In the views:</b> drag to orbit · Shift+drag to pan · wheel to zoom · "
                      "F to fit · F1 lists every key and gesture"),
                   this);
    gestures->setWordWrap(true);
    grid->addWidget(gestures, 2, 0, 1, 3);

    rebuildRecent();
    views_->installEventFilter(this);
    model::Document& document = session_.document();
    for (auto signal : {&model::Document::hoopAdded, &model::Document::hoopRemoved})
        connect(&document, signal, this, &StartPanel::follow);
    connect(&document, &model::Document::documentReset, this, &StartPanel::follow);
    connect(&session_.files(), &DocumentFiles::currentPathChanged, this,
            &StartPanel::rebuildRecent);
    follow();
}

QStringList StartPanel::examples() {
    QStringList paths;
    for (const Example& example : kExamples)
        paths << QStringLiteral(":/examples/%1.sculpt").arg(QLatin1String(example.file));
    return paths;
}

bool StartPanel::openExample(const QString& resourcePath) {
    QFile file(resourcePath);
    if (!file.open(QIODevice::ReadOnly))
        return false;
    const model::SculptFile::ReadResult read = model::SculptFile::read(file.readAll());
    if (!read.ok)
        return false;
    return session_.files().newFromData(read.data);
}

void StartPanel::rebuildRecent() {
    while (QLayoutItem* item = recent_->takeAt(0)) {
        delete item->widget();
        delete item;
    }
    const QStringList files = session_.files().recentFiles();
    if (files.isEmpty())
        return;
    recent_->addWidget(new QLabel(tr("<b>Recent</b>"), this));
    for (const QString& path : files.mid(0, 5)) {
        auto* button = new QPushButton(QFileInfo(path).fileName(), this);
        button->setToolTip(QDir::toNativeSeparators(path));
        connect(button, &QPushButton::clicked, this,
                [this, path] { session_.files().openOrShow(path); });
        recent_->addWidget(button);
    }
    recent_->addStretch(1);
}

void StartPanel::follow() {
    const bool empty = session_.document().hoops().empty();
    if (!empty)
        dismissed_ = false; // the next empty scene (File → New) shows it again
    setVisible(empty && !dismissed_);
    if (isVisible()) {
        place();
        raise();
    }
}

void StartPanel::place() {
    adjustSize();
    const QSize size = sizeHint().boundedTo(views_->size() - QSize(20, 20));
    resize(size);
    move((views_->width() - size.width()) / 2, (views_->height() - size.height()) / 2);
}

bool StartPanel::eventFilter(QObject* watched, QEvent* event) {
    if (watched == views_ && (event->type() == QEvent::Resize || event->type() == QEvent::Show))
        place();
    return QFrame::eventFilter(watched, event);
}

} // namespace app
