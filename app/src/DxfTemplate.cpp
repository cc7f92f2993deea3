// DxfTemplate: the template layout written as an AutoCAD 2000 DXF through dxflib (see the header).
#include "DxfTemplate.h"

#include <dl_dxf.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryFile>

#include <filesystem>
#include <memory>
#include <string>
#include <system_error>

namespace app {

namespace {

struct Layer {
    const char* name;
    int colour; // AutoCAD colour index
    int width;  // lineweight, 1/100 mm
};

// Laser-cutter habit: red = cut, blue = holes, the rest engraved or drawn in other colours.
constexpr Layer kLayers[] = {
    {"OUTLINE", 1, 30},    // red
    {"HOLES", 5, 25},      // blue
    {"CENTRELINE", 4, 13}, // cyan
    {"MARKINGS", 8, 18},   // grey
    {"LABELS", 7, 18},     // white / black
};

/// Text for a DXF 2000 TEXT entity: printable ASCII as is; the degree, diameter and plus-minus
/// signs as AutoCAD's control codes %%d, %%c and %%p (every CAD font has them), a percent sign as
/// %%% (literal); every other character as \U+XXXX (how AutoCAD writes Unicode in drawings of
/// that version); control characters dropped.
std::string dxfText(const QString& text) {
    std::string out;
    for (const char32_t c : text.toUcs4()) {
        if (c == U'\u00B0') {
            out += "%%d";
        } else if (c == U'\u2300') {
            out += "%%c";
        } else if (c == U'\u00B1') {
            out += "%%p";
        } else if (c == U'%') {
            out += "%%%"; // a literal percent sign, never the start of a control code
        } else if (c >= 0x20 && c < 0x7F) {
            out += static_cast<char>(c);
        } else if (c > 0x7F && c <= 0xFFFF) {
            out += "\\U+" + QString::number(static_cast<uint>(c), 16)
                                .toUpper()
                                .rightJustified(4, QLatin1Char('0'))
                                .toStdString();
        } else if (c > 0xFFFF) {
            out += '?';
        }
    }
    return out;
}

DL_Attributes on(const char* layer) {
    return DL_Attributes(layer, 256, -1, "BYLAYER", 1.0); // colour, width, type: by layer
}

void writeRectangle(DL_Dxf& dxf, DL_WriterA& dw, double x0, double y0, double x1, double y1,
                    const char* layer) {
    dxf.writePolyline(dw, DL_PolylineData(4, 0, 0, 1), on(layer)); // flag 1: closed
    dxf.writeVertex(dw, DL_VertexData(x0, y0));
    dxf.writeVertex(dw, DL_VertexData(x1, y0));
    dxf.writeVertex(dw, DL_VertexData(x1, y1));
    dxf.writeVertex(dw, DL_VertexData(x0, y1));
    dxf.writePolylineEnd(dw);
}

void writeDrawing(DL_Dxf& dxf, DL_WriterA& dw, const TemplateLayout& t) {
    const double h = t.heightMm;
    auto Y = [h](double y) { return h - y; }; // the layout's y runs down, DXF's up

    dxf.writeHeader(dw);
    dw.dxfString(9, "$INSUNITS"); // drawing units: 4 = millimetres
    dw.dxfInt(70, 4);
    dw.dxfString(9, "$MEASUREMENT"); // metric
    dw.dxfInt(70, 1);
    dw.dxfString(9, "$LUNITS"); // decimal
    dw.dxfInt(70, 2);
    dw.dxfString(9, "$DWGCODEPAGE");
    dw.dxfString(3, "ANSI_1252");
    auto point = [&dw](const char* name, double x, double y, bool withZ) {
        dw.dxfString(9, name);
        dw.dxfReal(10, x);
        dw.dxfReal(20, y);
        if (withZ)
            dw.dxfReal(30, 0.0);
    };
    point("$EXTMIN", 0.0, 0.0, true); // the drawing's extent: the template
    point("$EXTMAX", t.widthMm, h, true);
    point("$LIMMIN", 0.0, 0.0, false);
    point("$LIMMAX", t.widthMm, h, false);
    dw.sectionEnd();

    dw.sectionTables();
    dxf.writeVPort(dw);
    dw.tableLinetypes(3);
    dxf.writeLinetype(dw, DL_LinetypeData("BYBLOCK", "BYBLOCK", 0, 0, 0.0));
    dxf.writeLinetype(dw, DL_LinetypeData("BYLAYER", "BYLAYER", 0, 0, 0.0));
    dxf.writeLinetype(dw, DL_LinetypeData("CONTINUOUS", "Continuous", 0, 0, 0.0));
    dw.tableEnd();
    dw.tableLayers(1 + int(std::size(kLayers)));
    dxf.writeLayer(dw, DL_LayerData("0", 0), DL_Attributes("", 7, -3, "CONTINUOUS", 1.0));
    for (const Layer& layer : kLayers)
        dxf.writeLayer(dw, DL_LayerData(layer.name, 0),
                       DL_Attributes("", layer.colour, layer.width, "CONTINUOUS", 1.0));
    dw.tableEnd();
    dw.tableStyle(1);
    dxf.writeStyle(dw, DL_StyleData("Standard", 0, 0.0, 1.0, 0.0, 0, 2.5, "txt", ""));
    dw.tableEnd();
    dxf.writeView(dw);
    dxf.writeUcs(dw);
    dw.tableAppid(1);
    dxf.writeAppid(dw, "ACAD");
    dw.tableEnd();
    dxf.writeDimStyle(dw, 1.0, 1.0, 1.0, 1.0, 1.0);
    dxf.writeBlockRecord(dw);
    dw.tableEnd();
    dw.sectionEnd();

    dw.sectionBlocks();
    for (const char* block : {"*Model_Space", "*Paper_Space", "*Paper_Space0"}) {
        dxf.writeBlock(dw, DL_BlockData(block, 0, 0.0, 0.0, 0.0));
        dxf.writeEndBlock(dw, block);
    }
    dw.sectionEnd();

    dw.sectionEntities();
    writeRectangle(dxf, dw, 0.0, 0.0, t.widthMm, h, "OUTLINE");
    for (const TemplateLayout::Rect& r : t.rects)
        if (r.rect.width() > 1e-9 && r.rect.height() > 1e-9)
            writeRectangle(dxf, dw, r.rect.left(), Y(r.rect.bottom()), r.rect.right(),
                           Y(r.rect.top()), "MARKINGS");
    for (const auto& [lines, layer] :
         {std::pair{&t.lines, "MARKINGS"}, std::pair{&t.centreLines, "CENTRELINE"}})
        for (const TemplateLayout::Line& l : *lines)
            dxf.writeLine(dw, DL_LineData(l.a.x(), Y(l.a.y()), 0.0, l.b.x(), Y(l.b.y()), 0.0),
                          on(layer));
    for (const TemplateLayout::Circle& c : t.circles)
        dxf.writeCircle(dw, DL_CircleData(c.centre.x(), Y(c.centre.y()), 0.0, c.radiusMm),
                        on("HOLES"));
    for (const TemplateLayout::Text& x : t.texts) {
        // Left-aligned text stands on its first point; centred (1) and right (2) on the second.
        const int justify = x.align < 0 ? 0 : (x.align > 0 ? 2 : 1);
        const double px = x.at.x(), py = Y(x.at.y());
        dxf.writeText(dw,
                      DL_TextData(px, py, 0.0, px, py, 0.0, x.sizeMm, 1.0, 0, justify, 0,
                                  dxfText(x.text), "Standard", 0.0),
                      on("LABELS"));
    }
    dw.sectionEnd();

    dxf.writeObjects(dw);
    dxf.writeObjectsEnd(dw);
    dw.dxfEOF();
}

} // namespace

QStringList templateDxfLayers() {
    QStringList names;
    for (const Layer& layer : kLayers)
        names << QLatin1String(layer.name);
    return names;
}

bool writeTemplateDxf(const TemplateLayout& layout, const QString& path, QString* error) {
    auto fail = [&](const QString& why) {
        if (error)
            *error = QStringLiteral("cannot write '%1': %2").arg(path, why);
        return false;
    };
    const QFileInfo target(path);
    if (target.exists() && target.isDir())
        return fail(QStringLiteral("it is a folder"));
    QTemporaryFile staged(target.absoluteDir().filePath(QStringLiteral(".template-XXXXXX.dxf")));
    if (!staged.open())
        return fail(staged.errorString());
    staged.close();
    {
        DL_Dxf dxf;
        std::unique_ptr<DL_WriterA> dw(
            dxf.out(QFile::encodeName(staged.fileName()).constData(), DL_Codes::AC1015));
        if (!dw || dw->openFailed())
            return fail(QStringLiteral("the DXF file could not be opened"));
        writeDrawing(dxf, *dw, onePieceLayout(layout));
        dw->close();
    }
    QFile written(staged.fileName());
    if (!written.open(QIODevice::ReadOnly) || written.size() < 64)
        return fail(QStringLiteral("the DXF file was not written"));
    written.seek(written.size() - 16);
    if (!written.readAll().trimmed().endsWith("EOF"))
        return fail(QStringLiteral("the DXF file is incomplete (disk full?)"));
    written.close();
    std::error_code ec;
    std::filesystem::rename(QFile::encodeName(staged.fileName()).toStdString(),
                            QFile::encodeName(target.absoluteFilePath()).toStdString(), ec);
    if (ec)
        return fail(QString::fromLocal8Bit(ec.message().c_str()));
    staged.setAutoRemove(false); // renamed: nothing left to remove
    return true;
}

} // namespace app
