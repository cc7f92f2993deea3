// The pattern editor (see PatternEditorDock.h).
#include "PatternEditorDock.h"

#include "Edits.h"

#include "model/Document.h"
#include "model/Patterns.h"
#include "model/commands/StringingCommands.h"
#include "views/Selection.h"

#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QPainter>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace app {

PatternDiagram::PatternDiagram(QWidget* parent) : QWidget(parent) {
    setMinimumHeight(120);
    setObjectName(QStringLiteral("PatternDiagram"));
}

void PatternDiagram::setPairs(int fromCount, int toCount, std::vector<std::pair<int, int>> pairs,
                              const QColor& colour) {
    fromCount_ = fromCount;
    toCount_ = toCount;
    pairs_ = std::move(pairs);
    colour_ = colour;
    update();
}

void PatternDiagram::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), palette().base());
    if (fromCount_ <= 0 || toCount_ <= 0) {
        p.setPen(palette().color(QPalette::PlaceholderText));
        p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap,
                   tr("Select a stringing or one of its sectors to see its pattern"));
        return;
    }
    const double margin = 16.0;
    const double top = 24.0;
    const double bottom = height() - 24.0;
    auto x = [&](int i, int n) {
        return n == 1 ? width() / 2.0 : margin + (width() - 2 * margin) * i / double(n - 1);
    };
    QColor line = colour_.lightness() > 200 ? QColor(90, 90, 110) : colour_;
    line.setAlpha(170);
    p.setPen(QPen(line, 1.2));
    for (const auto& [a, b] : pairs_)
        p.drawLine(QPointF(x(a, fromCount_), top), QPointF(x(b, toCount_), bottom));
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(40, 40, 50));
    for (int i = 0; i < fromCount_; ++i)
        p.drawEllipse(QPointF(x(i, fromCount_), top), 2.5, 2.5);
    for (int i = 0; i < toCount_; ++i)
        p.drawEllipse(QPointF(x(i, toCount_), bottom), 2.5, 2.5);
    p.setPen(palette().color(QPalette::Text));
    p.drawText(QRectF(0, 0, width(), top - 6), Qt::AlignCenter,
               tr("first sector: %1 holes").arg(fromCount_));
    p.drawText(QRectF(0, bottom + 6, width(), 18), Qt::AlignCenter,
               tr("second sector: %1 holes · %2 strings").arg(toCount_).arg(pairs_.size()));
}

PatternEditorDock::PatternEditorDock(model::Document& document, views::SelectionModel& selection,
                                     QWidget* parent)
    : QDockWidget(tr("Pattern"), parent), document_(document), selection_(selection) {
    setObjectName(QStringLiteral("PatternEditorDock"));
    auto* page = new QWidget(this);
    auto* layout = new QVBoxLayout(page);
    title_ = new QLabel(page);
    title_->setWordWrap(true);
    layout->addWidget(title_);
    pattern_ = new QComboBox(page);
    const model::PatternRegistry& registry = model::PatternRegistry::instance();
    for (const QString& name : registry.names()) {
        const model::PatternDefinition* def = registry.find(name);
        pattern_->addItem(def->displayName, name);
        pattern_->setItemData(pattern_->count() - 1, def->description, Qt::ToolTipRole);
    }
    connect(pattern_, &QComboBox::activated, this, [this](int index) {
        if (!current_)
            return;
        edits::setPattern(document_, current_, pattern_->itemData(index).toString());
    });
    layout->addWidget(pattern_);
    parameters_ = new QWidget(page);
    parameterForm_ = new QFormLayout(parameters_);
    parameterForm_->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(parameters_);
    diagram_ = new PatternDiagram(page);
    layout->addWidget(diagram_, 1);
    connect_ = new QPushButton(tr("String the Two Selected Sectors"), page);
    connect_->setToolTip(tr("Select two sectors on different hoops (Ctrl+click), then join them"));
    connect(connect_, &QPushButton::clicked, this, &PatternEditorDock::connectSelectedSectors);
    layout->addWidget(connect_);
    setWidget(page);

    connect(&selection_, &views::SelectionModel::changed, this, &PatternEditorDock::follow);
    connect(&document_, &model::Document::stringingChanged, this, [this](model::StringingId id) {
        if (id == current_)
            refresh();
    });
    connect(&document_, &model::Document::stringingRemoved, this, &PatternEditorDock::follow);
    connect(&document_, &model::Document::stringingAdded, this, &PatternEditorDock::follow);
    connect(&document_, &model::Document::documentReset, this, &PatternEditorDock::follow);
    follow();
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
    if (!stringing) {
        title_->setText(tr("No stringing selected"));
        diagram_->setPairs(0, 0, {}, QColor());
        return;
    }
    title_->setText(
        tr("<b>%1</b>").arg(stringing->name.isEmpty() ? tr("Stringing") : stringing->name));
    pattern_->setCurrentIndex(pattern_->findData(stringing->pattern.name));
    const model::PatternRegistry& registry = model::PatternRegistry::instance();
    if (const model::PatternDefinition* def = registry.find(stringing->pattern.name)) {
        const model::PatternSpec complete = registry.withDefaults(stringing->pattern);
        for (const model::PatternParameter& parameter : def->parameters) {
            auto* box = new QSpinBox(parameters_);
            box->setRange(parameter.minimum, parameter.maximum);
            box->setValue(complete.parameters.value(parameter.key));
            box->setKeyboardTracking(false);
            const QString key = parameter.key;
            connect(box, &QSpinBox::valueChanged, this, [this, key](int value) {
                edits::setPatternParameter(document_, current_, key, value);
            });
            parameterForm_->addRow(parameter.label + QLatin1Char(':'), box);
        }
    }
    const model::Sector* from = document_.sector(stringing->from);
    const model::Sector* to = document_.sector(stringing->to);
    std::vector<std::pair<int, int>> pairs;
    for (const model::AnchorPair& pair : document_.anchorPairs(current_))
        pairs.emplace_back(pair.from, pair.to);
    diagram_->setPairs(from ? from->anchorCount : 0, to ? to->anchorCount : 0, std::move(pairs),
                       stringing->colour);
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
