// Strings as shader-expanded lines of their true diameter (see StringLineMapper.h).
#include "StringLineMapper.h"

#include "RenderPipeline.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkDataObject.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLHelper.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>
#include <vtkShader.h>
#include <vtkShaderProgram.h>
#include <vtk_glew.h>

#include <string>

namespace views::detail {

vtkStandardNewMacro(StringLineMapper);

namespace {

// VTK's wide-line geometry shader with its replacement tags (colour, clipping, picking...), but
// each end as wide as the string's radius projected there, at least the least half width, plus
// the fringe in which the coverage falls to zero. The side coordinate (pixels from the centre
// line) and the true half width go to the fragment shader without perspective.
const char* const kGeometryShader = R"GLSL(
//VTK::System::Dec
//VTK::PositionVC::Dec
//VTK::PrimID::Dec
//VTK::Color::Dec
//VTK::Normal::Dec
//VTK::Light::Dec
//VTK::TCoord::Dec
//VTK::Picking::Dec
//VTK::DepthPeeling::Dec
//VTK::Clip::Dec
//VTK::Output::Dec

uniform vec2 stringViewport;
uniform float stringProjScale;
in vec2 stringWidthVSOutput[];
noperspective out float stringSideGSOutput;
noperspective out float stringHalfGSOutput;

layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;

void main()
{
  vec4 p[2];
  p[0] = gl_in[0].gl_Position;
  p[1] = gl_in[1].gl_Position;
  // Clip against the near plane, so that an end behind the camera does not flip the strip.
  float n0 = p[0].z + p[0].w;
  float n1 = p[1].z + p[1].w;
  if (n0 < 0.0 && n1 < 0.0)
    return;
  if (n0 < 0.0)
    p[0] = mix(p[0], p[1], n0 / (n0 - n1));
  else if (n1 < 0.0)
    p[1] = mix(p[1], p[0], n1 / (n1 - n0));
  vec2 halfVp = 0.5 * stringViewport;
  vec2 along = p[1].xy / p[1].w * halfVp - p[0].xy / p[0].w * halfVp;
  float len = length(along);
  along = len > 1e-6 ? along / len : vec2(1.0, 0.0);
  vec2 across = vec2(-along.y, along.x);

  for (int j = 0; j < 4; j++)
  {
    int i = j / 2;
    float side = (j % 2 == 0) ? -1.0 : 1.0;
    float halfPx = max(stringWidthVSOutput[i].x * stringProjScale * halfVp.y / max(p[i].w, 1e-6),
                       stringWidthVSOutput[i].y);
    float drawn = halfPx + 0.75;

    //VTK::PrimID::Impl

    //VTK::Clip::Impl

    //VTK::Color::Impl

    //VTK::Normal::Impl

    //VTK::Light::Impl

    //VTK::TCoord::Impl

    //VTK::DepthPeeling::Impl

    //VTK::Picking::Impl

    //VTK::PositionVC::Impl

    stringSideGSOutput = side * drawn;
    stringHalfGSOutput = halfPx;
    gl_Position = vec4(p[i].xy + across * (side * drawn) / halfVp * p[i].w, p[i].z, p[i].w);
    EmitVertex();
  }
  EndPrimitive();
}
)GLSL";

// After VTK's (unlit) colour: the coverage of this pixel by the string's cross-section (a
// band of half width h centred at distance d: the overlap of [d - 0.5, d + 0.5] with [-h, h])
// as alpha, and a head-lit cylinder's shading across it. Below a pixel the shading is its mean
// across the cylinder (0.6 + 0.4·π/4, and 0.2·0.341 of the glint), so the look does not jump.
const char* const kFragmentShade = R"GLSL(
  {
    float sideS = stringSideGSOutput;
    float halfS = stringHalfGSOutput;
    float distS = abs(sideS);
    float coverS = clamp(min(distS + 0.5, halfS) - max(distS - 0.5, -halfS), 0.0, 1.0);
    if (stringHardEdges != 0)
      coverS = distS <= max(halfS, 0.5) ? 1.0 : 0.0;
    if (coverS <= 0.0)
      discard;
    float acrossS = clamp(sideS / max(halfS, 0.5), -1.0, 1.0);
    float facingS = sqrt(max(0.0, 1.0 - acrossS * acrossS));
    float roundS = smoothstep(0.5, 2.0, halfS);
    float shadeS = mix(0.914, 0.6 + 0.4 * facingS, roundS);
    float glintS = mix(0.068, 0.2 * pow(facingS, 12.0), roundS);
    gl_FragData[0] = vec4(min(gl_FragData[0].rgb * shadeS + vec3(glintS), vec3(1.0)),
                          gl_FragData[0].a * coverS);
  }
)GLSL";

void substitute(vtkShader* shader, const std::string& tag, const std::string& replacement) {
    std::string source = shader->GetSource();
    vtkShaderProgram::Substitute(source, tag, replacement, false);
    shader->SetSource(source);
}

} // namespace

StringLineMapper::StringLineMapper() {
    MapDataArrayToVertexAttribute("stringWidthMC", widthArrayName(),
                                  vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
}

void StringLineMapper::GetShaderTemplate(std::map<vtkShader::Type, vtkShader*> shaders,
                                         vtkRenderer* ren, vtkActor* act) {
    Superclass::GetShaderTemplate(shaders, ren, act);
    // Keep the tags: VTK's own replacements come after these.
    substitute(shaders[vtkShader::Vertex], "//VTK::Color::Dec",
               "in vec2 stringWidthMC;\nout vec2 stringWidthVSOutput;\n//VTK::Color::Dec");
    substitute(shaders[vtkShader::Vertex], "//VTK::Color::Impl",
               "stringWidthVSOutput = stringWidthMC;\n  //VTK::Color::Impl");
    shaders[vtkShader::Geometry]->SetSource(kGeometryShader);
    substitute(shaders[vtkShader::Fragment], "//VTK::Color::Dec",
               "noperspective in float stringSideGSOutput;\n"
               "noperspective in float stringHalfGSOutput;\n"
               "uniform int stringHardEdges;\n//VTK::Color::Dec");
    substitute(shaders[vtkShader::Fragment], "//VTK::Light::Impl",
               std::string("//VTK::Light::Impl\n") + kFragmentShade);
}

void StringLineMapper::SetMapperShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren,
                                                 vtkActor* act) {
    Superclass::SetMapperShaderParameters(cellBO, ren, act);
    vtkShaderProgram* program = cellBO.Program;
    if (!program)
        return;
    int width = 1, height = 1;
    ren->GetTiledSize(&width, &height);
    const float viewport[2] = {float(std::max(width, 1)), float(std::max(height, 1))};
    program->SetUniform2f("stringViewport", viewport);
    // The projection's y scale: a length r at clip depth w spans r·P11/w of the half height
    // (perspective and parallel alike; explicit, head-tracked projections too).
    // The (aspect, near, far) overload: the camera keeps that matrix. The (renderer) one returns a
    // new matrix for the caller to delete, which leaked two a frame here (LeakSanitizer).
    vtkMatrix4x4* projection =
        ren->GetActiveCamera()->GetProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1.0, 1.0);
    program->SetUniformf("stringProjScale", float(projection->GetElement(1, 1)));
    program->SetUniformi("stringHardEdges", hardStringEdges(ren) ? 1 : 0);
}

void StringLineMapper::RenderPieceDraw(vtkRenderer* ren, vtkActor* act) {
    auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
    if (!window)
        return Superclass::RenderPieceDraw(ren, act);
    vtkOpenGLState* state = window->GetState();
    const bool blending = state->GetEnumState(GL_BLEND);
    int blendFunc[4];
    state->GetBlendFuncState(blendFunc);
    state->vtkglEnable(GL_BLEND);
    state->vtkglBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE,
                                  GL_ONE_MINUS_SRC_ALPHA);
    Superclass::RenderPieceDraw(ren, act);
    state->vtkglBlendFuncSeparate(GLenum(blendFunc[0]), GLenum(blendFunc[1]), GLenum(blendFunc[2]),
                                  GLenum(blendFunc[3]));
    state->SetEnumState(GL_BLEND, blending);
}

} // namespace views::detail
