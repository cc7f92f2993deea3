// Strings: all of the scene's in one poly-data, drawn at their true diameter (see
// Representation.h and StringLineMapper.h).
#include "Representation.h"
#include "StringLineMapper.h"

#include "model/Document.h"
#include "model/Finishes.h"
#include "views/DocumentScene.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cstring>

namespace views::detail {

namespace {
constexpr float kSelectedHalfWidthPx = 1.5f; // a selected stringing: at least 3 px wide
constexpr float kHairlineHalfWidthPx = 0.5f; // without tubes: every string one pixel wide
constexpr double kLeastRadiusMm = 0.05;
} // namespace

StringingRepresentation::StringingRepresentation(SceneContext& context)
    : Representation(context), all_(vtkSmartPointer<vtkPolyData>::New()),
      actor_(vtkSmartPointer<vtkActor>::New()) {
    vtkNew<StringLineMapper> mapper;
    mapper->SetInputData(all_);
    mapper->ScalarVisibilityOn();
    mapper->SetScalarModeToUsePointData();
    mapper->SetColorModeToDirectScalars();
    actor_->SetMapper(mapper);
    actor_->GetProperty()->LightingOff(); // the mapper shades the strings as cylinders
    actor_->GetProperty()->SetLineWidth(1.0f);
}

StringingRepresentation::~StringingRepresentation() = default;

std::vector<vtkProp*> StringingRepresentation::props() const {
    return {actor_.Get()};
}

void StringingRepresentation::attach(vtkRenderer* renderer) {
    Representation::attach(renderer);
    keepLast();
}

void StringingRepresentation::keepLast() {
    for (vtkRenderer* renderer : ctx_.renderers) {
        vtkPropCollection* props = renderer->GetViewProps();
        if (!props->IsItemPresent(actor_) || props->GetLastProp() == actor_.Get())
            continue;
        // Reordered in the collection itself: RemoveViewProp would release the actor's
        // graphics resources (a new upload of every string).
        props->RemoveItem(actor_); // actor_ keeps its reference
        props->AddItem(actor_);
    }
}

void StringingRepresentation::documentChanged() {
    ctx_.removeProp(actor_);
    stringings_.clear();
    order_.clear();
    for (const model::Stringing& stringing : ctx_.document.stringings()) {
        Entry entry;
        entry.lines = vtkSmartPointer<vtkPolyData>::New();
        stringings_.emplace(stringing.id, entry);
    }
    for (const model::Stringing& stringing : ctx_.document.stringings())
        update(stringing.id);
    layout();
    ctx_.addProp(actor_);
}

void StringingRepresentation::stringingChanged(model::StringingId id) {
    const model::Stringing* stringing = ctx_.document.stringing(id);
    auto it = stringings_.find(id);
    if (!stringing) {
        if (it != stringings_.end()) {
            stringings_.erase(it);
            layout();
        }
        return;
    }
    const vtkIdType before = it == stringings_.end() ? -1 : it->second.count;
    if (it == stringings_.end()) {
        Entry entry;
        entry.lines = vtkSmartPointer<vtkPolyData>::New();
        it = stringings_.emplace(id, entry).first;
    }
    update(id);
    if (it->second.count != before) {
        layout(); // strings added or removed: every range after it moves
        return;
    }
    writeGeometry(it->second);
    writeAppearance(id, it->second);
    markModified();
}

void StringingRepresentation::selectionChanged() {
    for (const auto& [id, entry] : stringings_)
        writeAppearance(id, entry);
    markModified();
}

void StringingRepresentation::widthChanged() {
    selectionChanged();
}

void StringingRepresentation::posesChanged() {
    bool counts = false;
    for (auto& [id, entry] : stringings_) {
        const vtkIdType before = entry.count;
        update(id);
        counts = counts || entry.count != before;
    }
    if (counts)
        return layout();
    for (const auto& [id, entry] : stringings_)
        writeGeometry(entry);
    markModified();
}

bool StringingRepresentation::pick(vtkProp* prop, vtkIdType cell, PickResult& result) const {
    if (prop != actor_.Get() || cell < 0)
        return false;
    for (const model::StringingId& id : order_) {
        const Entry& entry = stringings_.at(id);
        if (cell >= entry.first && cell < entry.first + entry.count) {
            result.hit = true;
            result.item = SelectionItem::stringing(id);
            result.stringIndex = static_cast<int>(cell - entry.first);
            return true;
        }
    }
    return false;
}

vtkPolyData* StringingRepresentation::lines(model::StringingId id) const {
    auto it = stringings_.find(id);
    return it == stringings_.end() ? nullptr : it->second.lines.Get();
}

vtkPolyData* StringingRepresentation::allStrings() const {
    return all_.Get();
}

std::pair<vtkIdType, vtkIdType> StringingRepresentation::range(model::StringingId id) const {
    auto it = stringings_.find(id);
    if (it == stringings_.end())
        return {-1, 0};
    return {it->second.first, it->second.count};
}

void StringingRepresentation::setTubes(bool tubes) {
    if (tubes_ == tubes)
        return;
    tubes_ = tubes;
    selectionChanged(); // the widths of every string
}

void StringingRepresentation::setTensions(model::StringingId id,
                                          const std::vector<double>& tensionsN) {
    if (tensionsN.empty())
        tensions_.erase(id);
    else
        tensions_[id] = tensionsN;
    auto it = stringings_.find(id);
    if (it == stringings_.end())
        return;
    writeAppearance(id, it->second);
    markModified();
}

void StringingRepresentation::clearTensions() {
    tensions_.clear();
    selectionChanged();
}

// This stringing's own lines (its shadow draws them); the merged copy is written by the caller.
void StringingRepresentation::update(model::StringingId id) {
    const model::Stringing* stringing = ctx_.document.stringing(id);
    auto it = stringings_.find(id);
    if (!stringing || it == stringings_.end())
        return;
    Segments segments;
    const Eigen::Isometry3d da = ctx_.delta(ctx_.hoopOfSector(stringing->from));
    const Eigen::Isometry3d db = ctx_.delta(ctx_.hoopOfSector(stringing->to));
    for (const model::StringSegment& s : ctx_.document.strings(id))
        segments.emplace_back(da * s.a, db * s.b);
    fillLines(it->second.lines, segments);
    it->second.count = static_cast<vtkIdType>(segments.size());
    ++builds_;
}

void StringingRepresentation::layout() {
    order_.clear();
    vtkIdType total = 0;
    for (const model::Stringing& stringing : ctx_.document.stringings()) {
        auto it = stringings_.find(stringing.id);
        if (it == stringings_.end())
            continue;
        it->second.first = total;
        total += it->second.count;
        order_.push_back(stringing.id);
    }
    vtkNew<vtkPoints> points;
    points->SetDataTypeToFloat();
    points->SetNumberOfPoints(2 * total);
    vtkNew<vtkIdTypeArray> offsets;
    offsets->SetNumberOfTuples(total + 1);
    vtkNew<vtkIdTypeArray> connectivity;
    connectivity->SetNumberOfTuples(2 * total);
    for (vtkIdType i = 0; i < total; ++i) {
        offsets->SetValue(i, 2 * i);
        connectivity->SetValue(2 * i, 2 * i);
        connectivity->SetValue(2 * i + 1, 2 * i + 1);
    }
    offsets->SetValue(total, 2 * total);
    vtkNew<vtkCellArray> cells;
    cells->SetData(offsets, connectivity);
    vtkNew<vtkUnsignedCharArray> colours;
    colours->SetName("Colours");
    colours->SetNumberOfComponents(3);
    colours->SetNumberOfTuples(2 * total);
    vtkNew<vtkFloatArray> widths;
    widths->SetName(StringLineMapper::widthArrayName());
    widths->SetNumberOfComponents(2);
    widths->SetNumberOfTuples(2 * total);
    all_->Initialize();
    all_->SetPoints(points);
    all_->SetLines(cells);
    all_->GetPointData()->SetScalars(colours);
    all_->GetPointData()->AddArray(widths);
    for (const model::StringingId& id : order_) {
        const Entry& entry = stringings_.at(id);
        writeGeometry(entry);
        writeAppearance(id, entry);
    }
    markModified();
    ++layouts_;
}

void StringingRepresentation::writeGeometry(const Entry& entry) {
    if (entry.count == 0)
        return;
    auto* source = vtkFloatArray::SafeDownCast(entry.lines->GetPoints()->GetData());
    auto* target = vtkFloatArray::SafeDownCast(all_->GetPoints()->GetData());
    if (!source || !target || source->GetNumberOfTuples() != 2 * entry.count)
        return;
    std::memcpy(target->GetPointer(6 * entry.first), source->GetPointer(0),
                sizeof(float) * size_t(6 * entry.count));
}

void StringingRepresentation::writeAppearance(model::StringingId id, const Entry& entry) {
    const model::Stringing* stringing = ctx_.document.stringing(id);
    auto* colours = vtkUnsignedCharArray::SafeDownCast(all_->GetPointData()->GetScalars());
    auto* widths = vtkFloatArray::SafeDownCast(
        all_->GetPointData()->GetArray(StringLineMapper::widthArrayName()));
    if (!stringing || !colours || !widths || entry.count == 0)
        return;
    const bool isSelected = ctx_.selected(SelectionItem::stringing(id));
    QColor own = stringing->colour;
    if (const model::Finish* finish = model::findFinish(stringing->finish))
        own = finish->colourFor(own);
    const QColor colour = isSelected ? kHighlight : own;
    // Tension colours replace the stringing's own (the selection shows as the wider lines).
    auto t = tensions_.find(id);
    const std::vector<double>* tensions =
        t != tensions_.end() && vtkIdType(t->second.size()) == entry.count ? &t->second : nullptr;
    const double breaking = std::max(1e-9, stringing->material.breakingLoadN);

    const float radius =
        tubes_ ? float(std::max(kLeastRadiusMm, 0.5 * stringing->material.diameterMm)) : 0.0f;
    float least = 0.5f * float(StringLineMapper::kLeastWidthPx);
    if (!tubes_)
        least = kHairlineHalfWidthPx;
    if (ctx_.stringLineWidth > 1.0f)
        least = std::max(least, 0.5f * ctx_.stringLineWidth);
    if (isSelected)
        least = std::max(least, kSelectedHalfWidthPx);

    unsigned char* c = colours->GetPointer(6 * entry.first);
    float* w = widths->GetPointer(4 * entry.first);
    for (vtkIdType i = 0; i < entry.count; ++i) {
        QColor stringColour = colour;
        if (tensions) {
            const double tension = (*tensions)[size_t(i)];
            stringColour = DocumentScene::tensionColour(tension / breaking, tension <= 1e-6);
        }
        for (int end = 0; end < 2; ++end) {
            c[6 * i + 3 * end] = static_cast<unsigned char>(stringColour.red());
            c[6 * i + 3 * end + 1] = static_cast<unsigned char>(stringColour.green());
            c[6 * i + 3 * end + 2] = static_cast<unsigned char>(stringColour.blue());
            w[4 * i + 2 * end] = radius;
            w[4 * i + 2 * end + 1] = least;
        }
    }
}

void StringingRepresentation::markModified() {
    all_->GetPoints()->Modified();
    if (vtkDataArray* colours = all_->GetPointData()->GetScalars())
        colours->Modified();
    if (vtkDataArray* widths = all_->GetPointData()->GetArray(StringLineMapper::widthArrayName()))
        widths->Modified();
    all_->Modified();
}

} // namespace views::detail
