// Render qualities and the VTK passes behind them (see RenderQuality.h and RenderPipeline.h).
#include "views/RenderQuality.h"

#include "RenderPipeline.h"

#include <vtkActor.h>
#include <vtkCameraPass.h>
#include <vtkFXAAOptions.h>
#include <vtkInformation.h>
#include <vtkInformationIntegerKey.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkLightsPass.h>
#include <vtkMapper.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpaquePass.h>
#include <vtkOpenGLFXAAPass.h>
#include <vtkOverlayPass.h>
#include <vtkPlaneSource.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderPassCollection.h>
#include <vtkRenderState.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSSAOPass.h>
#include <vtkSequencePass.h>
#include <vtkShadowMapBakerPass.h>
#include <vtkShadowMapPass.h>
#include <vtkSmartPointer.h>
#include <vtkTranslucentPass.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace views {

QString renderQualityName(RenderQuality quality) {
    switch (quality) {
    case RenderQuality::Draft:
        return QStringLiteral("draft");
    case RenderQuality::Edit:
        return QStringLiteral("edit");
    case RenderQuality::Presentation:
        return QStringLiteral("presentation");
    }
    return QStringLiteral("edit");
}

std::optional<RenderQuality> renderQualityFromName(const QString& name) {
    for (RenderQuality q : {RenderQuality::Draft, RenderQuality::Edit, RenderQuality::Presentation})
        if (name.compare(renderQualityName(q), Qt::CaseInsensitive) == 0)
            return q;
    return std::nullopt;
}

QStringList renderQualityNames() {
    return {renderQualityName(RenderQuality::Draft), renderQualityName(RenderQuality::Edit),
            renderQualityName(RenderQuality::Presentation)};
}

Eigen::Vector3d keyLightDirection() {
    return Eigen::Vector3d(0.25, -0.35, 1.0).normalized();
}

int exportSamplesPerPixel(RenderQuality quality) {
    switch (quality) {
    case RenderQuality::Draft:
        return 1;
    case RenderQuality::Edit:
        return 4;
    case RenderQuality::Presentation:
        return 9;
    }
    return 1;
}

namespace detail {

namespace {

vtkInformationIntegerKey* projectedShadowKey() {
    static vtkInformationIntegerKey* key =
        new vtkInformationIntegerKey("StringSculptProjectedShadow", "views::detail");
    return key;
}

bool isLitPolygonActor(vtkProp* prop) {
    auto* actor = vtkActor::SafeDownCast(prop);
    if (!actor || !actor->GetMapper() || !actor->GetProperty()->GetLighting() ||
        actor->GetProperty()->GetOpacity() < 1.0)
        return false;
    auto* data = vtkPolyData::SafeDownCast(actor->GetMapper()->GetInputDataObject(0, 0));
    return data && data->GetNumberOfPolys() + data->GetNumberOfStrips() > 0 &&
           data->GetNumberOfLines() == 0;
}

/// Renders its delegate with a subset of the render state's props.
class FilterPass : public vtkRenderPass {
public:
    static FilterPass* New();
    vtkTypeMacro(FilterPass, vtkRenderPass);

    enum class Keep { Receivers, Others, Casters };
    Keep keep = Keep::Others;
    vtkSmartPointer<vtkRenderPass> delegate;

    void Render(const vtkRenderState* s) override {
        NumberOfRenderedProps = 0;
        if (!delegate)
            return;
        std::vector<vtkProp*> props;
        props.reserve(size_t(s->GetPropArrayCount()));
        for (int i = 0; i < s->GetPropArrayCount(); ++i) {
            vtkProp* prop = s->GetPropArray()[i];
            if (isProjectedShadow(prop))
                continue;
            const bool receiver = isLitPolygonActor(prop);
            if (keep == Keep::Casters || (keep == Keep::Receivers) == receiver)
                props.push_back(prop);
        }
        vtkRenderState state(s->GetRenderer());
        state.SetPropArrayAndCount(props.data(), int(props.size()));
        state.SetFrameBuffer(s->GetFrameBuffer());
        state.SetRequiredKeys(s->GetRequiredKeys());
        vtkRenderer* renderer = s->GetRenderer();
        double viewport[4];
        renderer->GetViewport(viewport);
        if (keep == Keep::Casters) {
            // VTK 9.1 bakes the shadow map with the renderer's aspect ratio and reads it with 1:1:
            // bake with a square viewport.
            const int* size = renderer->GetRenderWindow()->GetSize();
            const double w = std::max(1, size[0]), h = std::max(1, size[1]);
            renderer->SetViewport(0.0, 0.0, std::min(1.0, h / w), std::min(1.0, w / h));
        }
        delegate->Render(&state);
        if (keep == Keep::Casters)
            renderer->SetViewport(viewport);
        NumberOfRenderedProps = delegate->GetNumberOfRenderedProps();
    }
    void ReleaseGraphicsResources(vtkWindow* window) override {
        if (delegate)
            delegate->ReleaseGraphicsResources(window);
    }
};
vtkStandardNewMacro(FilterPass);

vtkSmartPointer<vtkSequencePass> sequence(std::initializer_list<vtkRenderPass*> passes) {
    vtkNew<vtkRenderPassCollection> collection;
    for (vtkRenderPass* pass : passes)
        collection->AddItem(pass);
    auto seq = vtkSmartPointer<vtkSequencePass>::New();
    seq->SetPasses(collection);
    return seq;
}

vtkSmartPointer<FilterPass> filter(FilterPass::Keep keep, vtkRenderPass* delegate) {
    auto pass = vtkSmartPointer<FilterPass>::New();
    pass->keep = keep;
    pass->delegate = delegate;
    return pass;
}

} // namespace

void markProjectedShadow(vtkProp* prop) {
    if (!prop)
        return;
    if (!prop->GetPropertyKeys()) {
        vtkNew<vtkInformation> keys;
        prop->SetPropertyKeys(keys);
    }
    prop->GetPropertyKeys()->Set(projectedShadowKey(), 1);
}

bool isProjectedShadow(vtkProp* prop) {
    vtkInformation* keys = prop ? prop->GetPropertyKeys() : nullptr;
    return keys && keys->Has(projectedShadowKey()) && keys->Get(projectedShadowKey()) != 0;
}

namespace {
vtkInformationIntegerKey* hardStringEdgesKey() {
    static vtkInformationIntegerKey* key =
        new vtkInformationIntegerKey("StringSculptHardStringEdges", "views::detail");
    return key;
}
} // namespace

void setHardStringEdges(vtkRenderer* renderer, bool hard) {
    if (renderer)
        renderer->GetInformation()->Set(hardStringEdgesKey(), hard ? 1 : 0);
}

bool hardStringEdges(vtkRenderer* renderer) {
    vtkInformation* info = renderer ? renderer->GetInformation() : nullptr;
    return info && info->Has(hardStringEdgesKey()) && info->Get(hardStringEdgesKey()) != 0;
}

struct RenderPipeline::Private {
    vtkRenderer* renderer = nullptr;
    RenderQuality quality = RenderQuality::Draft;
    vtkSmartPointer<vtkRenderPass> pass; // the presentation passes, built on first use
    vtkSmartPointer<vtkSSAOPass> occlusion;
    vtkSmartPointer<vtkCameraPass> camera;
    vtkSmartPointer<vtkOpenGLFXAAPass> fxaa;
    vtkNew<vtkPlaneSource> floorSource;
    vtkNew<vtkActor> floor;
    vtkNew<vtkLight> key;
    vtkNew<vtkLight> fill;
    vtkNew<vtkFXAAOptions> fxaaOptions;
    bool floorAdded = false;
    bool editFxaa = false;    // edit quality asked for FXAA
    bool interacting = false; // the camera or an object is moving: edit quality skips FXAA

    void buildPasses() {
        if (camera)
            return;
        auto litOpaque = sequence({vtkNew<vtkLightsPass>(), vtkNew<vtkOpaquePass>()});
        auto bakeCamera = vtkSmartPointer<vtkCameraPass>::New();
        bakeCamera->SetDelegatePass(litOpaque);
        vtkNew<vtkShadowMapPass> shadows;
        shadows->SetOpaqueSequence(filter(FilterPass::Keep::Receivers, litOpaque));
        shadows->GetShadowMapBakerPass()->SetOpaqueSequence(
            filter(FilterPass::Keep::Casters, bakeCamera));
        shadows->GetShadowMapBakerPass()->SetResolution(2048);
        auto others = filter(FilterPass::Keep::Others, litOpaque);
        auto steps = sequence({vtkNew<vtkLightsPass>(), shadows->GetShadowMapBakerPass(), shadows,
                               others, vtkNew<vtkTranslucentPass>(), vtkNew<vtkOverlayPass>()});
        camera = vtkSmartPointer<vtkCameraPass>::New();
        camera->SetDelegatePass(steps);
        occlusion = vtkSmartPointer<vtkSSAOPass>::New();
        occlusion->SetDelegatePass(camera);
        occlusion->SetBlur(true);
        fxaa = vtkSmartPointer<vtkOpenGLFXAAPass>::New();
        fxaa->SetDelegatePass(occlusion);
        fxaa->SetFXAAOptions(fxaaOptions);
    }

    void placeFloorAndLights(const PipelineOptions& o) {
        const double* b = o.bounds;
        const double cx = (b[0] + b[1]) / 2, cy = (b[2] + b[3]) / 2;
        const double extent = std::max({b[1] - b[0], b[3] - b[2], 1.0});
        const double height = std::max(b[5] - o.groundZ, 1.0);
        // The floor: a square around the sculpture, just under the ground grid (2 m across about
        // the origin), wider than it.
        const double half =
            std::max({1100.0 + std::max(std::abs(cx), std::abs(cy)), 0.9 * extent + 1.2 * height});
        const double z = o.groundZ - 1.0;
        floorSource->SetOrigin(cx - half, cy - half, z);
        floorSource->SetPoint1(cx + half, cy - half, z);
        floorSource->SetPoint2(cx - half, cy + half, z);
        floorSource->Update();
        // The key light (keyLightDirection): directional, from high above, so shadows fall near
        // the sculpture's foot; the headlight fills what the key light leaves dark.
        const double reach = 4.0 * std::max(extent, height);
        const Eigen::Vector3d toLight = keyLightDirection();
        key->SetLightTypeToSceneLight();
        key->PositionalOff();
        key->SetFocalPoint(cx, cy, o.groundZ);
        key->SetPosition(cx + reach * toLight.x(), cy + reach * toLight.y(),
                         o.groundZ + reach * toLight.z());
        key->SetIntensity(0.75);
        key->SetShadowAttenuation(0.85);
        fill->SetLightTypeToHeadlight();
        fill->SetIntensity(0.45);
        const double diagonal = std::sqrt(extent * extent + height * height);
        occlusion->SetRadius(std::clamp(0.04 * diagonal, 5.0, 200.0));
        // The bias keeps the far floor, where depth is coarse, free of grain.
        occlusion->SetBias(std::max(0.1 * occlusion->GetRadius(), 0.003 * half));
        occlusion->SetKernelSize(unsigned(std::clamp(o.occlusionSamples, 1, 256)));
    }
};

RenderPipeline::RenderPipeline(vtkRenderer* renderer) : d_(new Private) {
    d_->renderer = renderer;
    // FXAA with a shorter end-of-edge search than VTK's default (invisible on strings and
    // hoops; on a loaded llvmpipe the cost measured the same within noise).
    d_->fxaaOptions->SetUseHighQualityEndpoints(false);
    d_->fxaaOptions->SetEndpointSearchIterations(4);
    renderer->SetFXAAOptions(d_->fxaaOptions);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(d_->floorSource->GetOutputPort());
    d_->floor->SetMapper(mapper);
    d_->floor->GetProperty()->SetColor(0.86, 0.87, 0.89);
    d_->floor->GetProperty()->SetAmbient(0.15);
    d_->floor->GetProperty()->SetDiffuse(0.85);
    d_->floor->GetProperty()->SetSpecular(0.0);
    d_->floor->PickableOff();
}

// The renderer keeps the passes, lights and floor it was given (reference counted): they are
// released with its window's graphics resources, which may still exist here.
RenderPipeline::~RenderPipeline() = default;

void RenderPipeline::setInteracting(bool interacting) {
    d_->interacting = interacting;
    if (d_->quality == RenderQuality::Edit)
        d_->renderer->SetUseFXAA(d_->editFxaa && !interacting);
}

RenderQuality RenderPipeline::quality() const {
    return d_->quality;
}

void RenderPipeline::setQuality(RenderQuality quality, const PipelineOptions& options) {
    vtkRenderer* r = d_->renderer;
    const bool wasPresentation = d_->quality == RenderQuality::Presentation;
    d_->quality = quality;
    setHardStringEdges(r, quality == RenderQuality::Draft);
    if (quality != RenderQuality::Presentation) {
        r->SetPass(nullptr);
        d_->editFxaa = quality == RenderQuality::Edit && options.fxaa;
        r->SetUseFXAA(d_->editFxaa && !d_->interacting);
        d_->floor->SetVisibility(false);
        if (wasPresentation) {
            r->RemoveAllLights(); // VTK makes its headlight again at the next render
            r->AutomaticLightCreationOn();
        }
        return;
    }
    d_->buildPasses();
    d_->placeFloorAndLights(options);
    r->SetUseFXAA(false);
    r->SetPass(options.fxaa ? static_cast<vtkRenderPass*>(d_->fxaa)
                            : static_cast<vtkRenderPass*>(d_->occlusion));
    if (!d_->floorAdded) {
        r->AddActor(d_->floor);
        d_->floorAdded = true;
    }
    d_->floor->SetVisibility(options.floor);
    if (!wasPresentation) {
        r->AutomaticLightCreationOff();
        r->RemoveAllLights();
        r->AddLight(d_->key);
        r->AddLight(d_->fill);
    }
}

} // namespace detail
} // namespace views
