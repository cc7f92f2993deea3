// Strings as lines and tubes, coloured per stringing or by tension (see Representation.h).
#include "Representation.h"

#include "model/Document.h"
#include "views/DocumentScene.h"

#include <vtkActor.h>
#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>

namespace views::detail {

StringingRepresentation::~StringingRepresentation() = default;

std::vector<vtkProp*> StringingRepresentation::props() const {
    std::vector<vtkProp*> out;
    for (const auto& [id, actors] : stringings_) {
        out.push_back(actors.actor);
        if (actors.tubes)
            out.push_back(actors.tubes);
    }
    return out;
}

void StringingRepresentation::documentChanged() {
    for (auto& [id, actors] : stringings_) {
        ctx_.removeProp(actors.actor);
        ctx_.removeProp(actors.tubes);
    }
    stringings_.clear();
    for (const model::Stringing& stringing : ctx_.document.stringings())
        update(stringing.id);
}

void StringingRepresentation::stringingChanged(model::StringingId id) {
    update(id);
}

void StringingRepresentation::selectionChanged() {
    for (auto& [id, actors] : stringings_)
        updateAppearance(id, actors);
}

void StringingRepresentation::posesChanged() {
    for (const model::Stringing& stringing : ctx_.document.stringings())
        update(stringing.id);
}

bool StringingRepresentation::pick(vtkProp* prop, vtkIdType cell, PickResult& result) const {
    for (const auto& [id, actors] : stringings_) {
        if (actors.actor == prop) {
            result.hit = true;
            result.item = SelectionItem::stringing(id);
            result.stringIndex = static_cast<int>(cell);
            return true;
        }
    }
    return false;
}

vtkPolyData* StringingRepresentation::lines(model::StringingId id) const {
    auto it = stringings_.find(id);
    return it == stringings_.end() ? nullptr : it->second.lines.Get();
}

void StringingRepresentation::setTubes(bool tubes) {
    if (tubes_ == tubes)
        return;
    tubes_ = tubes;
    for (auto& [id, actors] : stringings_)
        updateTubes(id, actors);
}

void StringingRepresentation::setTensions(model::StringingId id,
                                          const std::vector<double>& tensionsN) {
    if (tensionsN.empty())
        tensions_.erase(id);
    else
        tensions_[id] = tensionsN;
    auto it = stringings_.find(id);
    if (it != stringings_.end())
        applyTensions(id, it->second);
}

void StringingRepresentation::clearTensions() {
    tensions_.clear();
    for (auto& [id, actors] : stringings_)
        applyTensions(id, actors);
}

void StringingRepresentation::update(model::StringingId id) {
    const model::Stringing* stringing = ctx_.document.stringing(id);
    if (!stringing)
        return remove(id);
    auto it = stringings_.find(id);
    if (it == stringings_.end()) {
        Actors actors;
        actors.lines = vtkSmartPointer<vtkPolyData>::New();
        actors.actor = makeActor(actors.lines);
        actors.actor->GetProperty()->LightingOff();
        actors.actor->GetProperty()->SetLineWidth(1.0f);
        ctx_.addProp(actors.actor);
        it = stringings_.emplace(id, actors).first;
    }
    Segments segments;
    const Eigen::Isometry3d da = ctx_.delta(ctx_.hoopOfSector(stringing->from));
    const Eigen::Isometry3d db = ctx_.delta(ctx_.hoopOfSector(stringing->to));
    for (const model::StringSegment& s : ctx_.document.strings(id))
        segments.emplace_back(da * s.a, db * s.b);
    fillLines(it->second.lines, segments);
    applyTensions(id, it->second);
    updateTubes(id, it->second);
    updateAppearance(id, it->second);
    ++builds_;
}

void StringingRepresentation::remove(model::StringingId id) {
    auto it = stringings_.find(id);
    if (it == stringings_.end())
        return;
    ctx_.removeProp(it->second.actor);
    ctx_.removeProp(it->second.tubes);
    stringings_.erase(it);
}

void StringingRepresentation::updateAppearance(model::StringingId id, Actors& actors) {
    const model::Stringing* stringing = ctx_.document.stringing(id);
    if (!stringing)
        return;
    const bool isSelected = ctx_.selected(SelectionItem::stringing(id));
    const QColor colour = isSelected ? kHighlight : stringing->colour;
    setColour(actors.actor->GetProperty(), colour);
    actors.actor->GetProperty()->SetLineWidth(
        std::max(ctx_.stringLineWidth, isSelected ? 3.0f : 1.0f));
    if (actors.tubes)
        setColour(actors.tubes->GetProperty(), colour);
}

void StringingRepresentation::updateTubes(model::StringingId id, Actors& actors) {
    const model::Stringing* stringing = ctx_.document.stringing(id);
    if (!tubes_ || !stringing) {
        if (actors.tubes)
            actors.tubes->SetVisibility(false);
        actors.actor->SetVisibility(true);
        return;
    }
    if (!actors.tubes) {
        actors.tubeFilter = vtkSmartPointer<vtkTubeFilter>::New();
        actors.tubeFilter->SetInputData(actors.lines);
        actors.tubeFilter->SetNumberOfSides(6);
        actors.tubeFilter->CappingOff();
        vtkNew<vtkPolyDataMapper> mapper;
        mapper->SetInputConnection(actors.tubeFilter->GetOutputPort());
        actors.tubes = vtkSmartPointer<vtkActor>::New();
        actors.tubes->SetMapper(mapper);
        actors.tubes->PickableOff();
        ctx_.addProp(actors.tubes);
        updateAppearance(id, actors);
        applyTensions(id, actors);
    }
    actors.tubeFilter->SetRadius(std::max(0.05, 0.5 * stringing->material.diameterMm));
    actors.tubes->SetVisibility(true);
    // The lines stay too: far away a tube is thinner than a pixel and would break up.
    actors.actor->SetVisibility(true);
}

void StringingRepresentation::applyTensions(model::StringingId id, Actors& actors) {
    auto t = tensions_.find(id);
    const model::Stringing* stringing = ctx_.document.stringing(id);
    const vtkIdType cells = actors.lines->GetNumberOfCells();
    if (t == tensions_.end() || !stringing || vtkIdType(t->second.size()) != cells) {
        actors.lines->GetCellData()->SetScalars(nullptr);
        actors.actor->GetMapper()->ScalarVisibilityOff();
        if (actors.tubes)
            actors.tubes->GetMapper()->ScalarVisibilityOff();
        return;
    }
    vtkNew<vtkUnsignedCharArray> colours;
    colours->SetName("Tension");
    colours->SetNumberOfComponents(3);
    colours->SetNumberOfTuples(cells);
    const double breaking = std::max(1e-9, stringing->material.breakingLoadN);
    for (vtkIdType i = 0; i < cells; ++i) {
        const double tension = t->second[size_t(i)];
        const QColor c = DocumentScene::tensionColour(tension / breaking, tension <= 1e-6);
        colours->SetTypedTuple(i, std::array<unsigned char, 3>{(unsigned char)c.red(),
                                                               (unsigned char)c.green(),
                                                               (unsigned char)c.blue()}
                                      .data());
    }
    actors.lines->GetCellData()->SetScalars(colours);
    actors.lines->Modified();
    for (vtkActor* a : {actors.actor.Get(), actors.tubes.Get()}) {
        if (!a)
            continue;
        a->GetMapper()->ScalarVisibilityOn();
        a->GetMapper()->SetScalarModeToUseCellData();
        a->GetMapper()->SetColorModeToDirectScalars();
    }
}

} // namespace views::detail
