// The Selector tool (see SelectorTool.h).
#include "SelectorTool.h"

#include "model/Document.h"
#include "model/UndoMacro.h"
#include "model/Validation.h"
#include "model/commands/SectorCommands.h"
#include "model/commands/StringingCommands.h"
#include "views/SceneView.h"
#include "views/Selection.h"

#include <QMenu>
#include <QMouseEvent>

#include <cmath>
#include <numbers>

namespace app {

namespace {

// The sector from a to b (arc lengths, mm) along a hoop of length L: on closed hoops the shorter
// way round, which may wrap past the seam.
std::pair<double, double> sectorSpan(double a, double b, double length, bool closed) {
    if (a > b)
        std::swap(a, b);
    if (closed && b - a > 0.5 * length)
        return {b / length, a / length}; // wraps
    return {a / length, b / length};
}

} // namespace

double SelectorTool::arcFraction(model::HoopId hoop, double arcLength) const {
    const double length = ctx_.document.solid(hoop).length();
    return length > 0 ? std::clamp(arcLength / length, 0.0, 1.0) : 0.0;
}

bool SelectorTool::mousePress(views::SceneView* view, QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || (event->modifiers() & Qt::ShiftModifier))
        return false; // Shift+drag pans the camera
    pressPos_ = event->position().toPoint();
    pressModifiers_ = event->modifiers();
    if (startEndDrag(view, pressPos_))
        return true;
    const views::PickResult pick = view->pickAt(pressPos_);
    if (pick.hit && pick.item.kind == views::SelectionItem::Kind::Hoop) {
        mode_ = Mode::Pending;
        hoop_ = model::HoopId(pick.item.id);
        startArc_ = endArc_ = pick.arcLength;
        sideRad_ = pick.profileAngle;
        return true;
    }
    // Elsewhere: a click selects on release; a drag orbits the camera.
    mode_ = Mode::Idle;
    if (!pick.hit) {
        if (!(event->modifiers() & Qt::ControlModifier))
            ctx_.selection.clear();
        return false;
    }
    if (event->modifiers() & Qt::ControlModifier)
        ctx_.selection.toggle(pick.item);
    else
        ctx_.selection.select(pick.item);
    return true;
}

bool SelectorTool::startEndDrag(views::SceneView* view, const QPoint& pos) {
    // A selected sector's first or last hole within a few pixels starts an end drag.
    for (const views::SelectionItem& item : ctx_.selection.items()) {
        if (item.kind != views::SelectionItem::Kind::Sector)
            continue;
        const model::SectorId id(item.id);
        const std::vector<model::Vec3>& holes = ctx_.document.anchorPoints(id);
        if (holes.empty())
            continue;
        const model::Sector* sector = ctx_.document.sector(id);
        const bool reversed = sector->direction == model::SectorDirection::Reverse;
        const QPointF first = view->project(holes.front());
        const QPointF last = view->project(holes.back());
        const double dFirst = QLineF(first, pos).length();
        const double dLast = QLineF(last, pos).length();
        if (std::min(dFirst, dLast) > 8.0)
            continue;
        mode_ = Mode::DragSectorEnd;
        draggedSector_ = id;
        // hole 0 is at `start` unless the sector runs in reverse.
        draggingStart_ = (dFirst <= dLast) != reversed;
        gesture_ = model::newGesture();
        return true;
    }
    return false;
}

bool SelectorTool::mouseMove(views::SceneView* view, QMouseEvent* event) {
    const QPoint pos = event->position().toPoint();
    switch (mode_) {
    case Mode::Idle:
        return false;
    case Mode::Pending:
        if (!isDrag(pressPos_, pos))
            return true;
        mode_ = Mode::DragSector;
        [[fallthrough]];
    case Mode::DragSector: {
        if (const model::Hoop* h = ctx_.document.hoop(hoop_); !h || h->shape.isMesh()) {
            // Dragging along an imported mesh part would make a sector: it has no holes.
            mode_ = Mode::Idle;
            ctx_.showMessage(
                tr("Cannot make a sector here: %1").arg(model::meshPartHasNoHolesMessage()));
            return true;
        }
        const views::PickResult pick = view->pickAt(pos);
        if (pick.hit && pick.item.kind == views::SelectionItem::Kind::Hoop &&
            pick.item.id == hoop_.value) {
            endArc_ = pick.arcLength;
            updateSectorPreview(view, endArc_);
        }
        return true;
    }
    case Mode::DragSectorEnd: {
        const model::Sector* sector = ctx_.document.sector(draggedSector_);
        if (!sector)
            return true;
        const views::PickResult pick = view->pickAt(pos);
        if (!pick.hit || pick.item.kind != views::SelectionItem::Kind::Hoop ||
            pick.item.id != sector->hoop.value)
            return true;
        const double f = arcFraction(sector->hoop, pick.arcLength);
        const double other = draggingStart_ ? sector->end : sector->start;
        if (std::abs(f - other) < 1e-3)
            return true; // would become the whole loop; keep the last good state
        model::Sector edited = *sector;
        (draggingStart_ ? edited.start : edited.end) = f;
        ctx_.document.undoStack().push(
            new model::EditSectorCommand(ctx_.document, edited, gesture_));
        return true;
    }
    }
    return false;
}

void SelectorTool::updateSectorPreview(views::SceneView* view, double toArc) {
    const sweep::HoopSolid& solid = ctx_.document.solid(hoop_);
    if (solid.isMesh() || solid.length() <= 0.0)
        return;
    const auto [start, end] = sectorSpan(startArc_, toArc, solid.length(), solid.closed());
    const Eigen::Isometry3d pose = ctx_.document.hoopTransform(hoop_);
    std::vector<Eigen::Vector3d> points;
    const double length = solid.length();
    const double span = end >= start ? end - start : 1.0 - start + end;
    const int n = std::max(2, static_cast<int>(span * 200));
    for (int i = 0; i <= n; ++i) {
        double f = start + span * i / n;
        if (f > 1.0)
            f -= 1.0;
        points.push_back(pose * solid.evaluate(f * length, sideRad_).position);
    }
    view->setOverlayPolyline(points);
    ctx_.showMessage(tr("Sector %1 mm long").arg(span * length, 0, 'f', 1));
}

void SelectorTool::finishNewSector(views::SceneView* view) {
    view->setOverlayPolyline({});
    const sweep::HoopSolid& solid = ctx_.document.solid(hoop_);
    if (std::abs(endArc_ - startArc_) < 2.0 || solid.isMesh() ||
        solid.length() <= 0.0) // too short to be meant
        return;
    const auto [start, end] = sectorSpan(startArc_, endArc_, solid.length(), solid.closed());
    model::Sector sector;
    sector.hoop = hoop_;
    sector.start = start;
    sector.end = end;
    sector.anchorCount = newSectorHoles_;
    sector.sideDeg = sideRad_ * 180.0 / std::numbers::pi;
    sector.name = tr("Sector %1").arg(ctx_.document.sectors().size() + 1);

    // A sector made while another hoop's sector is selected is strung to it at once.
    model::SectorId partner;
    for (const views::SelectionItem& item : ctx_.selection.items()) {
        if (item.kind != views::SelectionItem::Kind::Sector)
            continue;
        const model::Sector* other = ctx_.document.sector(model::SectorId(item.id));
        if (other && other->hoop != hoop_)
            partner = other->id;
    }
    auto* add = new model::AddSectorCommand(ctx_.document, sector);
    if (!add->problems().isEmpty()) {
        ctx_.showMessage(
            tr("Cannot make a sector here: %1").arg(add->problems().join(QStringLiteral("; "))));
        delete add;
        return;
    }
    const model::SectorId newId = add->sectorId();
    if (partner) {
        model::UndoMacro macro(ctx_.document.undoStack(), tr("Add strung sector"));
        ctx_.document.undoStack().push(add);
        model::Stringing stringing;
        stringing.from = partner;
        stringing.to = newId;
        stringing.name = tr("Stringing %1").arg(ctx_.document.stringings().size() + 1);
        ctx_.document.undoStack().push(new model::AddStringingCommand(ctx_.document, stringing));
        ctx_.showMessage(tr("Sector strung to the selected sector (basic pattern) — right-click "
                            "it to change the pattern"));
    } else {
        ctx_.document.undoStack().push(add);
        ctx_.showMessage(tr("Sector made — select it, then drag a sector on another hoop to "
                            "string the two"));
    }
    ctx_.selection.select(views::SelectionItem::sector(newId));
}

bool SelectorTool::mouseRelease(views::SceneView* view, QMouseEvent* event) {
    if (event->button() != Qt::LeftButton)
        return false;
    const Mode mode = mode_;
    mode_ = Mode::Idle;
    switch (mode) {
    case Mode::Idle:
        return false;
    case Mode::Pending: // a click on a hoop selects it
        if (pressModifiers_ & Qt::ControlModifier)
            ctx_.selection.toggle(views::SelectionItem::hoop(hoop_));
        else
            ctx_.selection.select(views::SelectionItem::hoop(hoop_));
        return true;
    case Mode::DragSector:
        finishNewSector(view);
        return true;
    case Mode::DragSectorEnd:
        gesture_ = 0;
        return true;
    }
    return false;
}

bool SelectorTool::fillContextMenu(views::SceneView* view, const QPoint& pos, QMenu* menu) {
    const views::PickResult pick = view->pickAt(pos);
    if (!pick.hit)
        return false;
    switch (pick.item.kind) {
    case views::SelectionItem::Kind::Sector:
        addSectorMenu(menu, ctx_.document, ctx_.selection, model::SectorId(pick.item.id), view);
        return true;
    case views::SelectionItem::Kind::Stringing:
        addStringingMenu(menu, ctx_.document, model::StringingId(pick.item.id), view);
        return true;
    case views::SelectionItem::Kind::Hoop:
        for (model::SectorId sector : ctx_.document.sectorsOf(model::HoopId(pick.item.id))) {
            const model::Sector* s = ctx_.document.sector(sector);
            QMenu* sub = menu->addMenu(s->name.isEmpty() ? tr("Sector") : s->name);
            addSectorMenu(sub, ctx_.document, ctx_.selection, sector, view);
        }
        return !menu->isEmpty();
    case views::SelectionItem::Kind::Hook:
        return false;
    }
    return false;
}

} // namespace app
