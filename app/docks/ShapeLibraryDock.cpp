// The shape library (see ShapeLibraryDock.h).
#include "ShapeLibraryDock.h"

#include "model/Document.h"
#include "model/commands/HoopCommands.h"
#include "views/Selection.h"

#include <QListWidget>
#include <QPainter>
#include <QPushButton>
#include <QVBoxLayout>

namespace app {

namespace {

sweep::CurveSpec shape(sweep::CurveSpec::Kind kind, double w, double h, double corner = 0.0,
                       int sides = 6, double exponent = 4.0) {
    sweep::CurveSpec c;
    c.kind = kind;
    c.width = w;
    c.height = h;
    c.cornerRadius = corner;
    c.sides = sides;
    c.exponent = exponent;
    return c;
}

// The shape's outline in its own plane, drawn from the swept centreline.
QIcon outlineIcon(const sweep::CurveSpec& curve) {
    QPixmap pixmap(64, 64);
    pixmap.fill(Qt::transparent);
    try {
        sweep::ProfileSpec profile;
        profile.width = profile.height = 4.0;
        const sweep::HoopSolid solid = sweep::HoopSolid::build(curve, profile);
        const auto& line = solid.centreline();
        double minX = 1e300, maxX = -1e300, minY = 1e300, maxY = -1e300;
        for (const auto& p : line) {
            minX = std::min(minX, p.x());
            maxX = std::max(maxX, p.x());
            minY = std::min(minY, p.y());
            maxY = std::max(maxY, p.y());
        }
        const double scale = 52.0 / std::max({maxX - minX, maxY - minY, 1e-9});
        QPolygonF polygon;
        for (const auto& p : line)
            polygon << QPointF(32 + (p.x() - 0.5 * (minX + maxX)) * scale,
                               32 - (p.y() - 0.5 * (minY + maxY)) * scale);
        QPainter painter(&pixmap);
        painter.setRenderHint(QPainter::Antialiasing);
        painter.setPen(
            QPen(QColor(0xb0, 0x6a, 0x2b), 4, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        if (solid.closed())
            painter.drawPolygon(polygon);
        else
            painter.drawPolyline(polygon);
    } catch (const sweep::SweepError&) {
    }
    return QIcon(pixmap);
}

} // namespace

ShapeLibraryDock::ShapeLibraryDock(model::Document& document, views::SelectionModel& selection,
                                   QWidget* parent)
    : QDockWidget(tr("Shape Library"), parent), document_(document), selection_(selection) {
    setObjectName(QStringLiteral("ShapeLibraryDock"));
    using K = sweep::CurveSpec::Kind;
    entries_ = {
        {tr("Circle Ø300"), shape(K::Circle, 300, 300)},
        {tr("Ellipse 400×250"), shape(K::Ellipse, 400, 250)},
        {tr("Rectangle 400×250"), shape(K::Rectangle, 400, 250, 40)},
        {tr("Triangle 350"), shape(K::Triangle, 350, 300, 30)},
        {tr("Hexagon Ø300"), shape(K::RegularPolygon, 300, 300, 15, 6)},
        {tr("Superellipse 300"), shape(K::Superellipse, 300, 300, 0, 6, 4.0)},
        {tr("Strut 400"), shape(K::LineSegment, 400, 400)},
    };
    auto* page = new QWidget(this);
    auto* layout = new QVBoxLayout(page);
    list_ = new QListWidget(page);
    list_->setObjectName(QStringLiteral("ShapeList"));
    list_->setViewMode(QListView::IconMode);
    list_->setIconSize(QSize(48, 48));
    list_->setResizeMode(QListView::Adjust);
    list_->setGridSize(QSize(96, 80));
    list_->setMovement(QListView::Static);
    for (const Entry& entry : entries_) {
        auto* item = new QListWidgetItem(outlineIcon(entry.curve), entry.name, list_);
        item->setToolTip(tr("Double-click to place a %1 hoop").arg(entry.name));
    }
    layout->addWidget(list_);
    auto* place = new QPushButton(tr("Place"), page);
    layout->addWidget(place);
    setWidget(page);
    connect(list_, &QListWidget::itemDoubleClicked, this,
            [this](QListWidgetItem* item) { this->place(list_->row(item)); });
    connect(place, &QPushButton::clicked, this, [this] {
        if (list_->currentRow() >= 0)
            this->place(list_->currentRow());
    });
}

model::HoopId ShapeLibraryDock::place(int row) {
    if (row < 0 || row >= int(entries_.size()))
        return model::HoopId();
    model::Hoop hoop;
    hoop.name = entries_[size_t(row)].name;
    hoop.shape.curve = entries_[size_t(row)].curve;
    hoop.shape.profile.width = hoop.shape.profile.height = 8.0;
    // Beside the sculpture, standing on its side, at a comfortable height.
    const Eigen::AlignedBox3d box = document_.bounds();
    const double x = box.isEmpty() ? 0.0 : box.max().x() + 0.6 * hoop.shape.curve.width + 50.0;
    hoop.pose.position = Eigen::Vector3d(x, 0.0, document_.scene().groundHeightMm + 400.0);
    hoop.colour = QColor::fromHsv(int(53 * document_.hoops().size()) % 360, 140, 210);
    auto* add = new model::AddHoopCommand(document_, hoop);
    if (!add->problems().isEmpty()) {
        delete add;
        return model::HoopId();
    }
    const model::HoopId id = add->hoopId();
    document_.undoStack().push(add);
    selection_.select(views::SelectionItem::hoop(id));
    return id;
}

} // namespace app
