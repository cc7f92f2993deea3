// StringLineMapper: draws the line cells of a poly-data as strings of their true diameter — a
// geometry shader expands each line into a camera-facing strip as wide as the string looks from
// the camera (its radius projected at each end), the fragment shader shades it as a cylinder —
// and a string thinner than a pixel as an anti-aliased line whose alpha is the pixel's coverage,
// so that many thin strings read as a density, not as moiré. One formula gives the coverage at
// every width (the overlap of the pixel with the string's cross-section), so nothing switches
// while zooming. Colours are the point scalars (two points per string); the width comes from the
// 2-component point array widthArrayName(): (radius in world mm, least half width in pixels).
// Blending is on while it draws; the strings' actor stays opaque (no translucent pass), so it
// should be the last opaque prop of its renderer (StringingRepresentation keeps it last).
#pragma once

#include <vtkOpenGLPolyDataMapper.h>

namespace views::detail {

class StringLineMapper : public vtkOpenGLPolyDataMapper {
public:
    static StringLineMapper* New();
    vtkTypeMacro(StringLineMapper, vtkOpenGLPolyDataMapper);

    /// The point array with (radius mm, least half width px) per point.
    static const char* widthArrayName() { return "StringWidth"; }
    /// Strings are drawn at least this wide (px): thinner ones keep this much ink.
    static constexpr double kLeastWidthPx = 0.35;

protected:
    StringLineMapper();
    ~StringLineMapper() override = default;

    void GetShaderTemplate(std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren,
                           vtkActor* act) override;
    void SetMapperShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren,
                                   vtkActor* act) override;
    void RenderPieceDraw(vtkRenderer* ren, vtkActor* act) override;

private:
    StringLineMapper(const StringLineMapper&) = delete;
    void operator=(const StringLineMapper&) = delete;
};

} // namespace views::detail
