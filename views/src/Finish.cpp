// Drawing finishes with VTK's PBR and image-based lighting (see Finish.h).
#include "Finish.h"

#include "Representation.h"
#include "model/Document.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOpenGLRenderer.h>
#include <vtkPBRLUTTexture.h>
#include <vtkPBRPrefilterTexture.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTexture.h>

#include <algorithm>
#include <cmath>

namespace views::detail {

namespace {

/// A small equirectangular "studio" (columns: azimuth, rows: elevation from the nadir up): a bright
/// sky fading to a light horizon, three soft boxes above, a darker floor. 8-bit RGB: float RGB
/// environments come out tinted on llvmpipe. Treated as linear values.
vtkSmartPointer<vtkImageData> studioImage() {
    constexpr int width = 128, height = 64;
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(width, height, 1);
    image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    for (int y = 0; y < height; ++y) {
        const double elevation = (y + 0.5) / height * 2.0 - 1.0; // -1 nadir .. 1 zenith
        for (int x = 0; x < width; ++x) {
            const double turns = 3.0 * x / width;
            const double inBox = turns - std::floor(turns);
            double value = elevation >= 0.0 ? 190.0 + 55.0 * elevation : 75.0 + 40.0 * elevation;
            if (elevation > 0.35 && elevation < 0.8 && inBox > 0.15 && inBox < 0.4)
                value = 255.0; // a soft box: the highlight metals show
            auto* p = static_cast<unsigned char*>(image->GetScalarPointer(x, y, 0));
            const auto v = static_cast<unsigned char>(std::clamp(value, 0.0, 255.0));
            // A touch warmer below, cooler above, like a room with a window.
            p[0] = static_cast<unsigned char>(std::clamp(v + (elevation < 0 ? 4 : -2), 0, 255));
            p[1] = v;
            p[2] = static_cast<unsigned char>(std::clamp(v + (elevation < 0 ? -4 : 3), 0, 255));
        }
    }
    return image;
}

vtkImageData* sharedStudio() {
    static vtkSmartPointer<vtkImageData> image = studioImage();
    return image;
}

} // namespace

double linearFromSrgb(double c) {
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

void applyFinish(vtkProperty* property, const model::Finish& finish, const QColor& own,
                 FinishShading shading) {
    const QColor colour = finish.colourFor(own);
    property->SetOpacity(finish.opacity);
    if (shading == FinishShading::Lines) {
        property->SetInterpolationToGouraud();
        property->SetColor(colour.redF(), colour.greenF(), colour.blueF());
        return;
    }
    property->SetInterpolationToPBR();
    // VTK's PBR works in linear colour and writes sRGB.
    property->SetColor(linearFromSrgb(colour.redF()), linearFromSrgb(colour.greenF()),
                       linearFromSrgb(colour.blueF()));
    property->SetMetallic(finish.metallic);
    property->SetRoughness(finish.roughness);
}

void applyPlain(vtkProperty* property, const QColor& colour) {
    property->SetInterpolationToGouraud();
    property->SetOpacity(1.0);
    property->SetColor(colour.redF(), colour.greenF(), colour.blueF());
}

void applyAppearance(vtkProperty* property, const QString& finishId, const QColor& colour,
                     FinishShading shading) {
    if (const model::Finish* finish = model::findFinish(finishId))
        applyFinish(property, *finish, colour, shading);
    else
        applyPlain(property, colour);
}

void setFinishLighting(vtkRenderer* renderer, bool on) {
    if (!renderer || finishLighting(renderer) == on)
        return;
    if (!on) {
        renderer->UseImageBasedLightingOff();
        return;
    }
    if (!renderer->GetEnvironmentTexture()) {
        if (auto* gl = vtkOpenGLRenderer::SafeDownCast(renderer)) {
            // Small tables: computed once per renderer, in software GL too.
            gl->GetEnvMapLookupTable()->SetLUTSize(128);
            gl->GetEnvMapPrefiltered()->SetPrefilterMaxSamples(64);
        }
        vtkNew<vtkTexture> texture;
        texture->SetInputData(sharedStudio());
        texture->MipmapOn();
        texture->InterpolateOn();
        renderer->SetEnvironmentTexture(texture, false);
        // World Z is up; the image's rows run from the nadir (row 0) to the zenith.
        renderer->SetEnvironmentUp(0.0, 0.0, 1.0);
        renderer->SetEnvironmentRight(1.0, 0.0, 0.0);
    }
    renderer->UseImageBasedLightingOn();
}

bool finishLighting(vtkRenderer* renderer) {
    return renderer && renderer->GetUseImageBasedLighting() && renderer->GetEnvironmentTexture();
}

bool documentUsesFinishes(const SceneContext& context) {
    const model::Document& d = context.document;
    return std::any_of(d.hoops().begin(), d.hoops().end(),
                       [](const model::Hoop& h) { return model::findFinish(h.finish); }) ||
           std::any_of(d.stringings().begin(), d.stringings().end(),
                       [](const model::Stringing& s) { return model::findFinish(s.finish); });
}

void updateFinishLighting(const SceneContext& context) {
    const bool on = documentUsesFinishes(context);
    for (vtkRenderer* renderer : context.renderers)
        setFinishLighting(renderer, on);
}

} // namespace views::detail
