// The option tables of render and buildsheet (see ViewsCommandSpecs.h).
#include "ViewsCommandSpecs.h"

namespace app::cli {

const CommandSpec& renderCommandSpec() {
    static const QString maxSide = QString::number(kRenderMaxSide);
    static const CommandSpec spec{
        .name = "render",
        .summary = "images up to " + maxSide + " px a side (8K UHD: --width 7680 --height 4320)",
        .positional = {.name = "FILE",
                       .help = "the .sculpt file; without it the empty scene",
                       .required = false},
        .options =
            {
                {.names = {"out"},
                 .valueName = "PNG",
                 .help = "the image to write (turntable: PNG_0000.png …)",
                 .required = true},
                {.names = {"size"},
                 .valueName = "WxH",
                 .help = "pixels, 16.." + maxSide + " a side; default 1280x800"},
                {.names = {"width"},
                 .valueName = "W",
                 .help = "pixels; alone, the height keeps --size's aspect"},
                {.names = {"height"},
                 .valueName = "H",
                 .help = "pixels; alone, the width keeps --size's aspect"},
                {.names = {"view"},
                 .valueName = "iso|front|top|side",
                 .help = "camera; default iso"},
                {.names = {"transparent"}, .help = "background at alpha 0"},
                {.names = {"no-grid"}, .help = "no ground grid and axes"},
                {.names = {"turntable"},
                 .valueName = "N",
                 .help = "N images (1..3600), the camera turning 360/N degrees each about the "
                         "vertical axis"},
                {.names = {"quality"},
                 .valueName = "draft|edit|presentation",
                 .help = "draft: no anti-aliasing; edit (default): supersampled; presentation: "
                         "also a lit floor, cast shadows and ambient occlusion"},
                {.names = {"video"},
                 .valueName = "OUT.mp4",
                 .help = "with --turntable: the images also as a video, 25 frames a second "
                         "(H.264, or MPEG-4 where FFmpeg lacks it; .mp4, .mkv, .mov, .avi)"},
            },
        .details = {"Rendering needs an X display (run under xvfb-run on a headless machine).",
                    "Presentation images average 9 sub-pixel samples per pixel, edit images 4 "
                    "(4 and 1 above 7 million pixels, 1 with FXAA above 16 million)."},
        .exitStatus = "0 written, 1 rendering failed, 2 bad input or usage (also an unwritable "
                      "--out)",
    };
    return spec;
}

const CommandSpec& buildSheetCommandSpec() {
    static const CommandSpec spec{
        .name = "buildsheet",
        .summary = "the build sheet for fabrication: holes, cut lengths, threading order (CSV), "
                   "1:1 drilling templates (SVG, PDF, DXF), summary.pdf",
        .positional = {.name = "FILE", .help = "the .sculpt file"},
        .options =
            {
                {.names = {"out"},
                 .valueName = "DIR",
                 .help = "the folder to write (created if missing)",
                 .required = true},
                {.names = {"knot-allowance"},
                 .valueName = "MM",
                 .help = "added to every cut length for the knots, 0..10000"},
                {.names = {"with-physics"},
                 .help = "stretch-correct the cut lengths by the strings' static tensions"},
                {.names = {"no-views"}, .help = "summary.pdf without the rendered views"},
                {.names = {"dxf"},
                 .help = "also each drilling template as DXF (AutoCAD 2000, mm; layers OUTLINE, "
                         "HOLES, CENTRELINE, MARKINGS, LABELS) for laser cutters and CNC"},
                {.names = {"hole-diameter"},
                 .valueName = "MM",
                 .help = "drill every hole this size, 0.1..100 (default: per sector, the thickest "
                         "string through it + 0.5 mm)"},
            },
        .details = {"See docs/BUILD_SHEETS.md. The summary's views need an X display; without one "
                    "the rest is",
                    "written and a warning printed."},
        .exitStatus = "0 written, 1 the work failed, 2 bad input or usage (also an --out that "
                      "cannot be written)",
        .needsGuiApplication = true,
    };
    return spec;
}

} // namespace app::cli
