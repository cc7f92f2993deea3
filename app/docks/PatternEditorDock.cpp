// The pattern editor (see PatternEditorDock.h).
#include "PatternEditorDock.h"

#include "Edits.h"
#include "PatternDiagram.h"

#include "model/Document.h"
#include "model/PatternFormula.h"
#include "model/PatternLibrary.h"
#include "model/Patterns.h"
#include "model/commands/StringingCommands.h"
#include "views/Selection.h"

#include <QAbstractTableModel>
#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QKeyEvent>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QTableView>
#include <QTextBlock>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <functional>

namespace app {

/// The pairs of a drawn pattern as a two-column table; an edit is reported to the panel, which
/// pushes it as an undo step and refreshes the table from the document.
class DrawnPairsModel : public QAbstractTableModel {
public:
    using EditFn = std::function<void(int row, int from, int to)>;
    DrawnPairsModel(EditFn edit, QObject* parent)
        : QAbstractTableModel(parent), edit_(std::move(edit)) {}

    void setPairs(std::vector<model::AnchorPair> pairs, int fromCount, int toCount) {
        beginResetModel();
        pairs_ = std::move(pairs);
        fromCount_ = fromCount;
        toCount_ = toCount;
        endResetModel();
    }
    int rowCount(const QModelIndex& parent = {}) const override {
        return parent.isValid() ? 0 : int(pairs_.size());
    }
    int columnCount(const QModelIndex& parent = {}) const override {
        return parent.isValid() ? 0 : 2;
    }
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override {
        if (role != Qt::DisplayRole)
            return {};
        if (orientation == Qt::Vertical)
            return section + 1;
        return section == 0 ? QObject::tr("From hole") : QObject::tr("To hole");
    }
    QVariant data(const QModelIndex& index, int role) const override {
        if (!index.isValid() || index.row() >= rowCount())
            return {};
        const model::AnchorPair& pair = pairs_[size_t(index.row())];
        const int value = index.column() == 0 ? pair.from : pair.to;
        const int limit = index.column() == 0 ? fromCount_ : toCount_;
        switch (role) {
        case Qt::DisplayRole:
        case Qt::EditRole:
            return value;
        case Qt::ForegroundRole:
            return value >= limit ? QVariant(QColor(200, 40, 40)) : QVariant();
        case Qt::ToolTipRole:
            return value >= limit ? QObject::tr("Beyond the sector's %1 holes: not strung until "
                                                "the sector has more holes")
                                        .arg(limit)
                                  : QVariant();
        default:
            return {};
        }
    }
    Qt::ItemFlags flags(const QModelIndex& index) const override {
        return QAbstractTableModel::flags(index) | Qt::ItemIsEditable;
    }
    bool setData(const QModelIndex& index, const QVariant& value, int role) override {
        if (role != Qt::EditRole || !index.isValid())
            return false;
        bool ok = false;
        const int v = value.toInt(&ok);
        if (!ok)
            return false;
        model::AnchorPair pair = pairs_[size_t(index.row())];
        (index.column() == 0 ? pair.from : pair.to) = v;
        // Pushed after the view has finished its edit: the push resets this model.
        const int row = index.row();
        QTimer::singleShot(0, this, [this, row, pair] { edit_(row, pair.from, pair.to); });
        return true;
    }

private:
    EditFn edit_;
    std::vector<model::AnchorPair> pairs_;
    int fromCount_ = 0;
    int toCount_ = 0;
};

namespace {

const QString kBuiltIn = QStringLiteral("builtin:");
const QString kLibrary = QStringLiteral("library:");
const QString kFormula = QStringLiteral("formula");
const QString kDrawn = QStringLiteral("drawn");

/// Whether two specs have the same rule (name aside).
bool sameRule(const model::PatternSpec& a, const model::PatternSpec& b) {
    if (a.kind != b.kind)
        return false;
    switch (a.kind) {
    case model::PatternKind::BuiltIn:
        return a.name == b.name;
    case model::PatternKind::Formula:
        return a.formula == b.formula;
    case model::PatternKind::Drawn:
        return a.pairs == b.pairs;
    }
    return false;
}

} // namespace

PatternEditorDock::PatternEditorDock(model::Document& document, views::SelectionModel& selection,
                                     QWidget* parent, const QString& libraryDirectory)
    : QDockWidget(tr("Pattern"), parent), document_(document), selection_(selection),
      library_(std::make_unique<model::PatternLibrary>(
          libraryDirectory.isEmpty() ? model::PatternLibrary::defaultDirectory()
                                     : libraryDirectory)) {
    setObjectName(QStringLiteral("PatternEditorDock"));
    auto* page = new QWidget(this);
    auto* layout = new QVBoxLayout(page);
    title_ = new QLabel(page);
    title_->setWordWrap(true);
    layout->addWidget(title_);

    auto* patternRow = new QHBoxLayout;
    pattern_ = new QComboBox(page);
    pattern_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    pattern_->setMinimumContentsLength(10);
    pattern_->setToolTip(tr("The stringing's pattern: built in, written as a formula, drawn by "
                            "hand, or from your pattern library"));
    connect(pattern_, &QComboBox::activated, this, &PatternEditorDock::choosePattern);
    patternRow->addWidget(pattern_, 1);
    libraryButton_ = new QToolButton(page);
    libraryButton_->setText(tr("Library"));
    libraryButton_->setToolTip(tr("Save this pattern to your library, or import and export "
                                  "pattern files to share them"));
    libraryButton_->setPopupMode(QToolButton::InstantPopup);
    auto* libraryMenu = new QMenu(libraryButton_);
    libraryMenu->addAction(tr("Save Pattern to Library…"), this,
                           &PatternEditorDock::saveToLibraryInteractive);
    libraryMenu->addAction(tr("Import Pattern File…"), this, &PatternEditorDock::importInteractive);
    libraryMenu->addAction(tr("Export Pattern File…"), this, &PatternEditorDock::exportInteractive);
    libraryMenu->addSeparator();
    libraryMenu->addAction(tr("Remove Pattern from Library…"), this,
                           &PatternEditorDock::removeFromLibraryInteractive);
    libraryButton_->setMenu(libraryMenu);
    patternRow->addWidget(libraryButton_);
    layout->addLayout(patternRow);

    parameters_ = new QWidget(page);
    parameterForm_ = new QFormLayout(parameters_);
    parameterForm_->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(parameters_);

    formulaPanel_ = new QWidget(page);
    auto* formulaLayout = new QVBoxLayout(formulaPanel_);
    formulaLayout->setContentsMargins(0, 0, 0, 0);
    formula_ = new QPlainTextEdit(formulaPanel_);
    formula_->setObjectName(QStringLiteral("PatternFormula"));
    formula_->setPlaceholderText(tr("j = (i + k) mod n, k = 1 in [0, n)"));
    formula_->setToolTip(
        tr("One string per line and hole i of the first sector: j = … (the hole of the second "
           "sector), or (from, to) if condition. Variables i, n, m, N = max(n, m) and your "
           "parameters (k = 1 in [0, n)). Operators + - * / mod, floor ceil min max abs gcd, "
           "comparisons, and/or/not, if … then … else. See docs/PATTERNS.md. Ctrl+Return "
           "applies."));
    QFont mono = formula_->font();
    mono.setFamily(QStringLiteral("DejaVu Sans Mono"));
    mono.setStyleHint(QFont::Monospace);
    formula_->setFont(mono);
    formula_->setMaximumHeight(90);
    formulaLayout->addWidget(formula_);
    auto* formulaRow = new QHBoxLayout;
    formulaError_ = new QLabel(formulaPanel_);
    formulaError_->setObjectName(QStringLiteral("PatternFormulaError"));
    formulaError_->setWordWrap(true);
    formulaError_->setStyleSheet(QStringLiteral("color: #b42020"));
    formulaRow->addWidget(formulaError_, 1);
    applyFormula_ = new QPushButton(tr("Apply"), formulaPanel_);
    applyFormula_->setToolTip(tr("Use this formula for the stringing (Ctrl+Return)"));
    connect(applyFormula_, &QPushButton::clicked, this, [this] { applyFormula(); });
    formulaRow->addWidget(applyFormula_);
    formulaLayout->addLayout(formulaRow);
    formula_->installEventFilter(this); // Ctrl+Return applies
    layout->addWidget(formulaPanel_);

    diagram_ = new PatternDiagram(page);
    connect(diagram_, &PatternDiagram::pairToggled, this, &PatternEditorDock::togglePair);
    connect(diagram_, &PatternDiagram::runDrawn, this, &PatternEditorDock::addRun);
    layout->addWidget(diagram_, 1);
    status_ = new QLabel(page);
    status_->setWordWrap(true);
    status_->setObjectName(QStringLiteral("PatternStatus"));
    layout->addWidget(status_);

    drawnPanel_ = new QWidget(page);
    auto* drawnLayout = new QVBoxLayout(drawnPanel_);
    drawnLayout->setContentsMargins(0, 0, 0, 0);
    pairsModel_ =
        new DrawnPairsModel([this](int row, int from, int to) { setPair(row, from, to); }, this);
    table_ = new QTableView(drawnPanel_);
    table_->setObjectName(QStringLiteral("PatternPairTable"));
    table_->setModel(pairsModel_);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    table_->verticalHeader()->setDefaultSectionSize(20);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setMinimumHeight(90);
    table_->setToolTip(tr("The drawn strings in lacing order; double-click a hole number to "
                          "change it"));
    drawnLayout->addWidget(table_);
    auto* drawnButtons = new QHBoxLayout;
    auto* remove = new QPushButton(tr("Remove Selected"), drawnPanel_);
    remove->setToolTip(tr("Remove the selected strings"));
    connect(remove, &QPushButton::clicked, this, &PatternEditorDock::removeSelectedPairs);
    drawnButtons->addWidget(remove);
    auto* clear = new QPushButton(tr("Clear"), drawnPanel_);
    clear->setToolTip(tr("Remove every drawn string, to draw from scratch"));
    connect(clear, &QPushButton::clicked, this, &PatternEditorDock::clearPairs);
    drawnButtons->addWidget(clear);
    drawnLayout->addLayout(drawnButtons);
    layout->addWidget(drawnPanel_, 1);

    connect_ = new QPushButton(tr("String the Two Selected Sectors"), page);
    connect_->setToolTip(tr("Select two sectors on different hoops (Ctrl+click), then join them"));
    connect(connect_, &QPushButton::clicked, this, &PatternEditorDock::connectSelectedSectors);
    layout->addWidget(connect_);
    // Small screens (a 1024×768 projector): the panel scrolls rather than clipping.
    auto* scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setWidget(page);
    setWidget(scroll);

    connect(&selection_, &views::SelectionModel::changed, this, &PatternEditorDock::follow);
    connect(&document_, &model::Document::stringingChanged, this, [this](model::StringingId id) {
        if (id == current_)
            refresh();
    });
    connect(&document_, &model::Document::stringingRemoved, this, &PatternEditorDock::follow);
    connect(&document_, &model::Document::stringingAdded, this, &PatternEditorDock::follow);
    connect(&document_, &model::Document::documentReset, this, &PatternEditorDock::follow);
    rebuildPatternBox();
    follow();
}

PatternEditorDock::~PatternEditorDock() = default;

bool PatternEditorDock::eventFilter(QObject* watched, QEvent* event) {
    if (watched == formula_ && event->type() == QEvent::KeyPress) {
        const auto* key = static_cast<QKeyEvent*>(event);
        if ((key->key() == Qt::Key_Return || key->key() == Qt::Key_Enter) &&
            (key->modifiers() & Qt::ControlModifier)) {
            applyFormula();
            return true;
        }
    }
    return QDockWidget::eventFilter(watched, event);
}

void PatternEditorDock::rebuildPatternBox() {
    pattern_->clear();
    const model::PatternRegistry& registry = model::PatternRegistry::instance();
    for (const QString& name : registry.names()) {
        const model::PatternDefinition* def = registry.find(name);
        pattern_->addItem(def->displayName, kBuiltIn + name);
        pattern_->setItemData(pattern_->count() - 1, def->description, Qt::ToolTipRole);
    }
    pattern_->insertSeparator(pattern_->count());
    pattern_->addItem(tr("Formula…"), kFormula);
    pattern_->setItemData(pattern_->count() - 1,
                          tr("Write the pattern as a formula of the hole index"), Qt::ToolTipRole);
    pattern_->addItem(tr("Drawn by Hand"), kDrawn);
    pattern_->setItemData(pattern_->count() - 1,
                          tr("Draw the strings hole by hole in the diagram below"),
                          Qt::ToolTipRole);
    const QList<model::LibraryPattern> entries = library_->entries();
    if (!entries.isEmpty())
        pattern_->insertSeparator(pattern_->count());
    for (const model::LibraryPattern& entry : entries) {
        pattern_->addItem(tr("Library: %1").arg(entry.name), kLibrary + entry.name);
        pattern_->setItemData(pattern_->count() - 1,
                              entry.description.isEmpty() ? tr("From your pattern library")
                                                          : entry.description,
                              Qt::ToolTipRole);
    }
}

void PatternEditorDock::follow() {
    model::StringingId next;
    int sectors = 0;
    for (const views::SelectionItem& item : selection_.items()) {
        if (item.kind == views::SelectionItem::Kind::Stringing && !next)
            next = model::StringingId(item.id);
        if (item.kind == views::SelectionItem::Kind::Sector) {
            ++sectors;
            if (!next) {
                const auto strung = document_.stringingsOf(model::SectorId(item.id));
                if (!strung.empty())
                    next = strung.front();
            }
        }
    }
    connect_->setEnabled(sectors == 2);
    if (next && !document_.stringing(next))
        next = model::StringingId();
    current_ = next;
    refresh();
}

bool PatternEditorDock::pushSpec(const model::PatternSpec& spec, const QString& text) {
    if (!current_)
        return false;
    QString problem;
    if (edits::setPatternSpec(document_, current_, spec, text, &problem))
        return true;
    if (!problem.isEmpty())
        status_->setText(problem);
    return false;
}

void PatternEditorDock::choosePattern(int index) {
    const model::Stringing* stringing = current_ ? document_.stringing(current_) : nullptr;
    if (!stringing)
        return;
    const QString data = pattern_->itemData(index).toString();
    const model::PatternSpec& now = stringing->pattern;
    if (data.startsWith(kBuiltIn)) {
        edits::setPattern(document_, current_, data.mid(kBuiltIn.size()));
    } else if (data == kFormula) {
        if (now.kind == model::PatternKind::Formula) {
            formula_->setFocus();
            return;
        }
        // Start from the same strings: a built-in as its formula, anything else as j = i.
        model::PatternSpec spec;
        spec.kind = model::PatternKind::Formula;
        spec.name = QStringLiteral("custom");
        spec.formula =
            now.kind == model::PatternKind::BuiltIn ? model::builtInFormula(now.name) : QString();
        if (spec.formula.isEmpty())
            spec.formula = QStringLiteral("j = i");
        else
            spec.parameters = now.parameters;
        pushSpec(spec, tr("Write pattern as formula"));
        formula_->setFocus();
    } else if (data == kDrawn) {
        if (now.kind == model::PatternKind::Drawn)
            return;
        model::PatternSpec spec;
        spec.kind = model::PatternKind::Drawn;
        spec.name = QStringLiteral("custom");
        spec.pairs = document_.anchorPairs(current_);
        pushSpec(spec, tr("Draw pattern by hand"));
    } else if (data.startsWith(kLibrary)) {
        const QString name = data.mid(kLibrary.size());
        for (const model::LibraryPattern& entry : library_->entries())
            if (entry.name == name) {
                pushSpec(entry.spec, tr("Use library pattern '%1'").arg(name));
                break;
            }
    }
    refresh();
}

void PatternEditorDock::refresh() {
    // The spin box that caused this refresh may still be in its signal: delete later.
    while (parameterForm_->rowCount() > 0) {
        const QFormLayout::TakeRowResult row = parameterForm_->takeRow(0);
        for (QLayoutItem* item : {row.labelItem, row.fieldItem}) {
            if (!item)
                continue;
            if (QWidget* w = item->widget()) {
                w->hide();
                w->deleteLater();
            }
            delete item;
        }
    }
    const model::Stringing* stringing = current_ ? document_.stringing(current_) : nullptr;
    pattern_->setEnabled(stringing);
    libraryButton_->setEnabled(stringing);
    status_->clear();
    if (!stringing) {
        title_->setText(tr("No stringing selected"));
        diagram_->setPairs(0, 0, {}, QColor());
        diagram_->setDrawable(false);
        formulaPanel_->hide();
        drawnPanel_->hide();
        formulaFor_ = model::StringingId();
        return;
    }
    const model::PatternSpec& spec = stringing->pattern;
    const model::Sector* from = document_.sector(stringing->from);
    const model::Sector* to = document_.sector(stringing->to);
    const int n = from ? from->anchorCount : 0;
    const int m = to ? to->anchorCount : 0;
    const QString name = stringing->name.isEmpty() ? tr("Stringing") : stringing->name;
    switch (spec.kind) {
    case model::PatternKind::BuiltIn:
        title_->setText(tr("<b>%1</b>").arg(name.toHtmlEscaped()));
        break;
    case model::PatternKind::Formula:
        title_->setText(
            tr("<b>%1</b> · formula '%2'").arg(name.toHtmlEscaped(), spec.name.toHtmlEscaped()));
        break;
    case model::PatternKind::Drawn:
        title_->setText(
            tr("<b>%1</b> · drawn '%2'").arg(name.toHtmlEscaped(), spec.name.toHtmlEscaped()));
        break;
    }

    // The pattern box: the built-in, the library entry of the same rule, or Formula / Drawn.
    QString data = spec.kind == model::PatternKind::BuiltIn   ? kBuiltIn + spec.name
                   : spec.kind == model::PatternKind::Formula ? kFormula
                                                              : kDrawn;
    if (spec.kind != model::PatternKind::BuiltIn)
        for (const model::LibraryPattern& entry : library_->entries())
            if (entry.name == spec.name && sameRule(entry.spec, spec))
                data = kLibrary + entry.name;
    pattern_->setCurrentIndex(pattern_->findData(data));

    // Parameters: a built-in's, or those the formula declares (ranges for these sectors).
    struct Row {
        QString key, label;
        int minimum, maximum, value;
    };
    QList<Row> rows;
    const model::PatternRegistry& registry = model::PatternRegistry::instance();
    if (spec.kind == model::PatternKind::BuiltIn) {
        if (const model::PatternDefinition* def = registry.find(spec.name)) {
            const model::PatternSpec complete = registry.withDefaults(spec);
            for (const model::PatternParameter& p : def->parameters)
                rows.append(
                    {p.key, p.label, p.minimum, p.maximum, complete.parameters.value(p.key)});
        }
    } else if (spec.kind == model::PatternKind::Formula) {
        const model::PatternFormula formula = model::PatternFormula::parse(spec.formula);
        for (const model::FormulaParameter& p : formula.parameters()) {
            int lo = 0, hi = 0;
            if (!formula.parameterRange(p.key, std::max(1, n), std::max(1, m), &lo, &hi))
                continue;
            rows.append(
                {p.key, p.key, lo, std::max(lo, hi), spec.parameters.value(p.key, p.defaultValue)});
        }
    }
    for (const Row& row : rows) {
        auto* box = new QSpinBox(parameters_);
        box->setRange(row.minimum, row.maximum);
        box->setValue(row.value);
        box->setKeyboardTracking(false);
        box->setToolTip(tr("From %1 to %2").arg(row.minimum).arg(row.maximum));
        const QString key = row.key;
        connect(box, &QSpinBox::valueChanged, this, [this, key](int value) {
            edits::setPatternParameter(document_, current_, key, value);
        });
        parameterForm_->addRow(row.label + QLatin1Char(':'), box);
    }

    // The formula editor keeps what the artist is typing unless the document's formula changed
    // (another stringing, an undo, a library pick).
    formulaPanel_->setVisible(spec.kind == model::PatternKind::Formula);
    if (spec.kind == model::PatternKind::Formula &&
        (formulaFor_ != current_ || formulaShown_ != spec.formula)) {
        formula_->setPlainText(spec.formula);
        formula_->setExtraSelections({});
        formulaError_->clear();
        formulaShown_ = spec.formula;
        formulaFor_ = current_;
    }

    std::vector<std::pair<int, int>> pairs;
    for (const model::AnchorPair& pair : document_.anchorPairs(current_))
        pairs.emplace_back(pair.from, pair.to);
    diagram_->setPairs(n, m, std::move(pairs), stringing->colour);
    diagram_->setDrawable(spec.kind == model::PatternKind::Drawn);

    drawnPanel_->setVisible(spec.kind == model::PatternKind::Drawn);
    if (spec.kind == model::PatternKind::Drawn) {
        pairsModel_->setPairs(spec.pairs, n, m);
        const auto beyond =
            std::count_if(spec.pairs.begin(), spec.pairs.end(),
                          [&](const model::AnchorPair& p) { return p.from >= n || p.to >= m; });
        if (beyond > 0)
            status_->setText(tr("%n drawn string(s) lie beyond the sectors' holes and are not "
                                "strung; add holes or remove them.",
                                nullptr, int(beyond)));
        else if (spec.pairs.empty())
            status_->setText(tr("Click a hole in each row to add a string."));
    } else if (spec.kind == model::PatternKind::Formula && n > 0 && m > 0) {
        const model::PatternEvaluation result = model::evaluatePattern(spec, n, m);
        if (result.error.isError())
            status_->setText(
                tr("For these sectors the formula fails: %1").arg(result.error.toString()));
    }
}

void PatternEditorDock::showFormulaError(const QString& message, int position) {
    formulaError_->setText(message);
    QList<QTextEdit::ExtraSelection> marks;
    if (position >= 0) {
        QTextEdit::ExtraSelection mark;
        mark.cursor = QTextCursor(formula_->document());
        const int length = formula_->document()->characterCount() - 1;
        const int at = std::clamp(position, 0, std::max(0, length - 1));
        mark.cursor.setPosition(at);
        mark.cursor.setPosition(std::min(at + 1, length), QTextCursor::KeepAnchor);
        mark.format.setUnderlineStyle(QTextCharFormat::WaveUnderline);
        mark.format.setUnderlineColor(QColor(200, 30, 30));
        mark.format.setBackground(QColor(255, 220, 220));
        marks.append(mark);
        QTextCursor cursor = formula_->textCursor();
        cursor.setPosition(at);
        formula_->setTextCursor(cursor);
    }
    formula_->setExtraSelections(marks);
}

bool PatternEditorDock::applyFormula() {
    const model::Stringing* stringing = current_ ? document_.stringing(current_) : nullptr;
    if (!stringing)
        return false;
    const QString text = formula_->toPlainText();
    model::FormulaError error;
    const model::PatternFormula formula = model::PatternFormula::parse(text, &error);
    if (!formula.isValid()) {
        showFormulaError(error.toString(), error.position);
        return false;
    }
    model::PatternSpec spec;
    spec.kind = model::PatternKind::Formula;
    spec.formula = text;
    spec.name = stringing->pattern.kind == model::PatternKind::Formula ? stringing->pattern.name
                                                                       : QStringLiteral("custom");
    // Keep the values of parameters the new text still declares.
    for (const model::FormulaParameter& p : formula.parameters())
        if (stringing->pattern.parameters.contains(p.key))
            spec.parameters.insert(p.key, stringing->pattern.parameters.value(p.key));
    const model::Sector* from = document_.sector(stringing->from);
    const model::Sector* to = document_.sector(stringing->to);
    if (from && to) {
        const model::PatternEvaluation result =
            model::evaluatePattern(model::PatternRegistry::instance().withDefaults(spec),
                                   from->anchorCount, to->anchorCount);
        if (result.error.isError()) {
            showFormulaError(result.error.toString(), result.error.position);
            return false;
        }
    }
    formulaError_->clear();
    formula_->setExtraSelections({});
    if (stringing->pattern.kind == model::PatternKind::Formula &&
        stringing->pattern.formula == text)
        return true; // nothing to change
    formulaShown_ = text;
    formulaFor_ = current_;
    QString problem;
    if (!edits::setPatternSpec(document_, current_, spec, tr("Edit pattern formula"), &problem) &&
        !problem.isEmpty()) {
        showFormulaError(problem, -1);
        return false;
    }
    return true;
}

void PatternEditorDock::togglePair(int from, int to) {
    const model::Stringing* stringing = current_ ? document_.stringing(current_) : nullptr;
    if (!stringing || stringing->pattern.kind != model::PatternKind::Drawn)
        return;
    model::PatternSpec spec = stringing->pattern;
    const model::AnchorPair pair{from, to};
    const auto it = std::find(spec.pairs.begin(), spec.pairs.end(), pair);
    if (it != spec.pairs.end()) {
        spec.pairs.erase(it);
        pushSpec(spec, tr("Remove string %1 → %2").arg(from).arg(to));
    } else {
        spec.pairs.push_back(pair);
        pushSpec(spec, tr("Add string %1 → %2").arg(from).arg(to));
    }
}

void PatternEditorDock::addRun(const std::vector<std::pair<int, int>>& run) {
    const model::Stringing* stringing = current_ ? document_.stringing(current_) : nullptr;
    if (!stringing || stringing->pattern.kind != model::PatternKind::Drawn)
        return;
    model::PatternSpec spec = stringing->pattern;
    int added = 0;
    for (const auto& [from, to] : run) {
        const model::AnchorPair pair{from, to};
        if (std::find(spec.pairs.begin(), spec.pairs.end(), pair) == spec.pairs.end()) {
            spec.pairs.push_back(pair);
            ++added;
        }
    }
    if (added > 0)
        pushSpec(spec, tr("Add %n string(s)", nullptr, added));
}

void PatternEditorDock::setPair(int row, int from, int to) {
    const model::Stringing* stringing = current_ ? document_.stringing(current_) : nullptr;
    if (!stringing || stringing->pattern.kind != model::PatternKind::Drawn ||
        row >= int(stringing->pattern.pairs.size()))
        return;
    const model::Sector* a = document_.sector(stringing->from);
    const model::Sector* b = document_.sector(stringing->to);
    if (!a || !b || from < 0 || to < 0 || from >= a->anchorCount || to >= b->anchorCount) {
        refresh();
        status_->setText(tr("Holes are numbered 0 to %1 in the first sector and 0 to %2 in the "
                            "second.")
                             .arg(a ? a->anchorCount - 1 : 0)
                             .arg(b ? b->anchorCount - 1 : 0));
        return;
    }
    model::PatternSpec spec = stringing->pattern;
    const model::AnchorPair pair{from, to};
    if (std::find(spec.pairs.begin(), spec.pairs.end(), pair) != spec.pairs.end()) {
        refresh();
        status_->setText(tr("String %1 → %2 is already drawn.").arg(from).arg(to));
        return;
    }
    spec.pairs[size_t(row)] = pair;
    if (!pushSpec(spec, tr("Edit string %1").arg(row + 1)))
        refresh();
}

void PatternEditorDock::removeSelectedPairs() {
    const model::Stringing* stringing = current_ ? document_.stringing(current_) : nullptr;
    if (!stringing || stringing->pattern.kind != model::PatternKind::Drawn)
        return;
    QList<int> rows;
    for (const QModelIndex& index : table_->selectionModel()->selectedRows())
        rows.append(index.row());
    if (rows.isEmpty())
        return;
    std::sort(rows.begin(), rows.end(), std::greater<>());
    model::PatternSpec spec = stringing->pattern;
    for (int row : rows)
        if (row < int(spec.pairs.size()))
            spec.pairs.erase(spec.pairs.begin() + row);
    pushSpec(spec, tr("Remove %n string(s)", nullptr, int(rows.size())));
}

void PatternEditorDock::clearPairs() {
    const model::Stringing* stringing = current_ ? document_.stringing(current_) : nullptr;
    if (!stringing || stringing->pattern.kind != model::PatternKind::Drawn ||
        stringing->pattern.pairs.empty())
        return;
    model::PatternSpec spec = stringing->pattern;
    spec.pairs.clear();
    pushSpec(spec, tr("Clear drawn strings"));
}

bool PatternEditorDock::saveToLibrary(const QString& name, const QString& description,
                                      QString* error) {
    const model::Stringing* stringing = current_ ? document_.stringing(current_) : nullptr;
    if (!stringing) {
        if (error)
            *error = tr("Select a stringing first.");
        return false;
    }
    model::LibraryPattern entry;
    entry.name = name.trimmed();
    entry.description = description;
    entry.spec = stringing->pattern;
    if (entry.spec.kind != model::PatternKind::BuiltIn)
        entry.spec.name = entry.name;
    if (!library_->save(entry, error))
        return false;
    rebuildPatternBox();
    // The stringing now uses the library pattern by its name.
    if (entry.spec.kind != model::PatternKind::BuiltIn && stringing->pattern.name != entry.name)
        pushSpec(entry.spec, tr("Name pattern '%1'").arg(entry.name));
    refresh();
    return true;
}

bool PatternEditorDock::exportPattern(const QString& path, QString* error) {
    const model::Stringing* stringing = current_ ? document_.stringing(current_) : nullptr;
    if (!stringing) {
        if (error)
            *error = tr("Select a stringing first.");
        return false;
    }
    model::LibraryPattern entry;
    entry.name = stringing->pattern.name;
    entry.spec = stringing->pattern;
    return model::PatternLibrary::writeFile(path, entry, error);
}

bool PatternEditorDock::importPattern(const QString& path, QString* error) {
    const std::optional<model::LibraryPattern> entry = model::PatternLibrary::readFile(path, error);
    if (!entry)
        return false;
    if (!library_->save(*entry, error))
        return false;
    rebuildPatternBox();
    if (current_)
        pushSpec(entry->spec, tr("Use library pattern '%1'").arg(entry->name));
    refresh();
    return true;
}

void PatternEditorDock::saveToLibraryInteractive() {
    const model::Stringing* stringing = current_ ? document_.stringing(current_) : nullptr;
    if (!stringing)
        return;
    bool ok = false;
    const QString suggested =
        stringing->pattern.name == QLatin1String("custom") ? QString() : stringing->pattern.name;
    const QString name =
        QInputDialog::getText(this, tr("Save Pattern to Library"), tr("Pattern name:"),
                              QLineEdit::Normal, suggested, &ok);
    if (!ok || name.trimmed().isEmpty())
        return;
    const QString description = QInputDialog::getText(this, tr("Save Pattern to Library"),
                                                      tr("One line describing it (optional):"),
                                                      QLineEdit::Normal, QString(), &ok);
    if (!ok)
        return;
    QString error;
    if (!saveToLibrary(name, description, &error))
        QMessageBox::warning(this, tr("Save Pattern"),
                             tr("The pattern could not be saved to the library: %1").arg(error));
}

void PatternEditorDock::importInteractive() {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Import Pattern"), QString(), tr("StringSculpt patterns (*.pattern.json *.json)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!importPattern(path, &error))
        QMessageBox::warning(this, tr("Import Pattern"),
                             tr("%1 could not be imported: %2").arg(path, error));
}

void PatternEditorDock::exportInteractive() {
    const model::Stringing* stringing = current_ ? document_.stringing(current_) : nullptr;
    if (!stringing)
        return;
    QString path = QFileDialog::getSaveFileName(
        this, tr("Export Pattern"), stringing->pattern.name + QStringLiteral(".pattern.json"),
        tr("StringSculpt patterns (*.pattern.json)"));
    if (path.isEmpty())
        return;
    if (!path.endsWith(QLatin1String(".json"), Qt::CaseInsensitive))
        path += QStringLiteral(".pattern.json");
    QString error;
    if (!exportPattern(path, &error))
        QMessageBox::warning(this, tr("Export Pattern"),
                             tr("%1 could not be written: %2").arg(path, error));
}

void PatternEditorDock::removeFromLibraryInteractive() {
    QStringList names;
    for (const model::LibraryPattern& entry : library_->entries())
        names << entry.name;
    if (names.isEmpty()) {
        QMessageBox::information(this, tr("Pattern Library"), tr("Your pattern library is empty."));
        return;
    }
    bool ok = false;
    const QString name = QInputDialog::getItem(this, tr("Remove Pattern from Library"),
                                               tr("Pattern:"), names, 0, false, &ok);
    if (!ok)
        return;
    QString error;
    if (!library_->remove(name, &error))
        QMessageBox::warning(this, tr("Pattern Library"),
                             tr("'%1' could not be removed: %2").arg(name, error));
    rebuildPatternBox();
    refresh();
}

void PatternEditorDock::connectSelectedSectors() {
    QList<model::SectorId> sectors;
    for (const views::SelectionItem& item : selection_.items())
        if (item.kind == views::SelectionItem::Kind::Sector)
            sectors.append(model::SectorId(item.id));
    if (sectors.size() != 2)
        return;
    model::Stringing stringing;
    stringing.from = sectors[0];
    stringing.to = sectors[1];
    stringing.name = tr("Stringing %1").arg(document_.stringings().size() + 1);
    auto* add = new model::AddStringingCommand(document_, stringing);
    if (!add->problems().isEmpty()) {
        title_->setText(add->problems().join(QLatin1Char('\n')));
        delete add;
        return;
    }
    const model::StringingId id = add->stringingId();
    document_.undoStack().push(add);
    selection_.select(views::SelectionItem::stringing(id));
}

} // namespace app
