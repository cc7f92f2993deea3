// interchange::exportDocument, each format read back by VTK (or, for X3D, which VTK cannot read,
// by QXmlStreamReader) — never by Assimp, which wrote it: vertex, triangle and line counts against
// the document's own meshes and strings, colours in the MTL / PLY / 3DS / X3D, glTF in metres and
// y-up, clear errors for bad options and paths, and the document untouched. Issue #18: glb colours
// linear (with alpha), only used glTF extensions named, the glb container valid; OBJ y-up by
// default with one `o` per part, `up` for OBJ/STL/PLY; X3D in metres, no empty ImageTexture.
#include "Builders.h"
#include "InterchangeTestSupport.h"

#include <interchange/Export.h>

#include <vtk3DSImporter.h>
#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkAlgorithm.h>
#include <vtkCompositeDataIterator.h>
#include <vtkDataArray.h>
#include <vtkGLTFReader.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QSet>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <QtTest>

#include <cstring>

using namespace testsupport;

namespace {

struct Counts {
    qint64 points = 0;
    qint64 polys = 0; // all triangles here
    qint64 lines = 0;
    Eigen::AlignedBox3d bounds;
    std::vector<QColor> colours; // per mesh where the reader gives them
};

void add(Counts& c, vtkPolyData* data) {
    if (!data)
        return;
    c.points += data->GetNumberOfPoints();
    c.polys += data->GetNumberOfPolys();
    c.lines += data->GetNumberOfLines();
    if (data->GetNumberOfPoints() > 0) {
        double b[6];
        data->GetBounds(b);
        c.bounds.extend(Eigen::Vector3d(b[0], b[2], b[4]));
        c.bounds.extend(Eigen::Vector3d(b[1], b[3], b[5]));
    }
}

template <class Reader> Counts readSimple(const QString& path) {
    vtkNew<Reader> reader;
    reader->SetFileName(QFile::encodeName(path).constData());
    reader->Update();
    Counts c;
    add(c, reader->GetOutput());
    return c;
}

Counts readStl(const QString& path) {
    vtkNew<vtkSTLReader> reader;
    reader->SetFileName(QFile::encodeName(path).constData());
    reader->MergingOff();
    reader->Update();
    Counts c;
    add(c, reader->GetOutput());
    return c;
}

Counts readPly(const QString& path) {
    vtkNew<vtkPLYReader> reader;
    reader->SetFileName(QFile::encodeName(path).constData());
    reader->Update();
    Counts c;
    vtkPolyData* out = reader->GetOutput();
    add(c, out);
    if (vtkDataArray* rgb = out->GetPointData()->GetScalars()) {
        if (rgb->GetNumberOfComponents() >= 3 && out->GetNumberOfPoints() > 0) {
            double* v = rgb->GetTuple(0);
            c.colours.push_back(QColor(int(v[0]), int(v[1]), int(v[2])));
        }
    }
    return c;
}

Counts readGlb(const QString& path) {
    vtkNew<vtkGLTFReader> reader;
    reader->SetFileName(QFile::encodeName(path).constData());
    reader->Update();
    Counts c;
    vtkMultiBlockDataSet* blocks = reader->GetOutput();
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(blocks->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
        add(c, vtkPolyData::SafeDownCast(it->GetCurrentDataObject()));
    return c;
}

Counts read3ds(const QString& path) {
    vtkNew<vtk3DSImporter> importer;
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    importer->SetRenderWindow(window);
    importer->SetFileName(QFile::encodeName(path).constData());
    importer->Read();
    Counts c;
    vtkActorCollection* actors = importer->GetRenderer()->GetActors();
    actors->InitTraversal();
    while (vtkActor* actor = actors->GetNextActor()) {
        // The importer feeds each mesh through a vtkStripper: count the triangles it is given.
        auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
        vtkAlgorithm* stripper = mapper ? mapper->GetInputAlgorithm() : nullptr;
        if (!stripper)
            continue;
        add(c, vtkPolyData::SafeDownCast(stripper->GetInputDataObject(0, 0)));
        double* d = actor->GetProperty()->GetDiffuseColor();
        c.colours.push_back(QColor::fromRgbF(float(d[0]), float(d[1]), float(d[2])));
    }
    return c;
}

/// X3D: every IndexedFaceSet's coordIndex (faces end with -1) and Coordinate points, and each
/// Material's diffuseColor.
Counts readX3d(const QString& path) {
    QFile file(path);
    Counts c;
    if (!file.open(QIODevice::ReadOnly))
        return c;
    QXmlStreamReader xml(&file);
    while (!xml.atEnd()) {
        if (xml.readNext() != QXmlStreamReader::StartElement)
            continue;
        const auto attributes = xml.attributes();
        if (xml.name() == QLatin1String("IndexedFaceSet")) {
            const QStringList indices = attributes.value(QLatin1String("coordIndex"))
                                            .toString()
                                            .split(QLatin1Char(' '), Qt::SkipEmptyParts);
            qint64 corners = 0;
            for (const QString& index : indices) {
                if (index == QLatin1String("-1")) {
                    if (corners == 3)
                        ++c.polys;
                    if (corners == 2)
                        ++c.lines;
                    corners = 0;
                } else {
                    ++corners;
                }
            }
        } else if (xml.name() == QLatin1String("Coordinate")) {
            const QStringList values = attributes.value(QLatin1String("point"))
                                           .toString()
                                           .split(QLatin1Char(' '), Qt::SkipEmptyParts);
            c.points += values.size() / 3;
            for (int i = 0; i + 2 < values.size(); i += 3)
                c.bounds.extend(Eigen::Vector3d(values[i].toDouble(), values[i + 1].toDouble(),
                                                values[i + 2].toDouble()));
        } else if (xml.name() == QLatin1String("Material")) {
            const QStringList rgb = attributes.value(QLatin1String("diffuseColor"))
                                        .toString()
                                        .split(QLatin1Char(' '), Qt::SkipEmptyParts);
            if (rgb.size() == 3)
                c.colours.push_back(
                    QColor::fromRgbF(rgb[0].toFloat(), rgb[1].toFloat(), rgb[2].toFloat()));
        }
    }
    if (xml.hasError())
        c.polys = -1;
    return c;
}

Counts readBack(const QString& extension, const QString& path) {
    if (extension == QLatin1String("obj"))
        return readSimple<vtkOBJReader>(path);
    if (extension == QLatin1String("stl"))
        return readStl(path);
    if (extension == QLatin1String("ply"))
        return readPly(path);
    if (extension == QLatin1String("glb"))
        return readGlb(path);
    if (extension == QLatin1String("3ds"))
        return read3ds(path);
    return readX3d(path);
}

/// The document's world box as a file holds it: scaled, and turned y-up where the format is.
Eigen::AlignedBox3d inFile(const Eigen::AlignedBox3d& world, bool yUp, double scale = 1.0) {
    if (!yUp)
        return Eigen::AlignedBox3d(world.min() * scale, world.max() * scale);
    return Eigen::AlignedBox3d(
        Eigen::Vector3d(world.min().x(), world.min().z(), -world.max().y()) * scale,
        Eigen::Vector3d(world.max().x(), world.max().z(), -world.min().y()) * scale);
}

/// World box of the hoops' meshes alone (Document::bounds() also holds strings and hooks).
Eigen::AlignedBox3d hoopBounds(const model::Document& doc) {
    Eigen::AlignedBox3d box;
    for (const model::Hoop& hoop : doc.hoops()) {
        const sweep::TriangleMesh& m = doc.solid(hoop.id).mesh();
        const Eigen::Isometry3d pose = doc.hoopTransform(hoop.id);
        for (std::size_t v = 0; v < m.vertexCount(); ++v)
            box.extend(pose * Eigen::Vector3d(m.positions[3 * v], m.positions[3 * v + 1],
                                              m.positions[3 * v + 2]));
    }
    return box;
}

bool sameColour(const QColor& a, const QColor& b, int tolerance = 2) {
    return std::abs(a.red() - b.red()) <= tolerance &&
           std::abs(a.green() - b.green()) <= tolerance &&
           std::abs(a.blue() - b.blue()) <= tolerance;
}

std::uint32_t u32(const QByteArray& bytes, qsizetype at) {
    std::uint32_t v = 0;
    std::memcpy(&v, bytes.constData() + at, 4);
    return v;
}

/// A glb's JSON chunk, after checking the container rules of glTF 2.0 §4.4 (magic, version,
/// total length, 4-byte aligned JSON chunk first, then an aligned BIN chunk inside the file);
/// *problem says what is wrong, and the object is empty.
QJsonObject glbJson(const QByteArray& bytes, QString* problem) {
    auto bad = [&](const QString& what) {
        *problem = what;
        return QJsonObject();
    };
    if (bytes.size() < 28 || !bytes.startsWith("glTF"))
        return bad(QStringLiteral("no glTF magic"));
    if (u32(bytes, 4) != 2)
        return bad(QStringLiteral("version %1, not 2").arg(u32(bytes, 4)));
    if (u32(bytes, 8) != static_cast<std::uint32_t>(bytes.size()))
        return bad(
            QStringLiteral("header length %1, file %2").arg(u32(bytes, 8)).arg(bytes.size()));
    const std::uint32_t jsonLength = u32(bytes, 12);
    if (u32(bytes, 16) != 0x4E4F534A || jsonLength % 4 != 0 || 20 + jsonLength > bytes.size())
        return bad(QStringLiteral("bad JSON chunk"));
    const qsizetype bin = 20 + jsonLength;
    if (bin + 8 > bytes.size() || u32(bytes, bin + 4) != 0x004E4942 || u32(bytes, bin) % 4 != 0 ||
        bin + 8 + qsizetype(u32(bytes, bin)) > bytes.size())
        return bad(QStringLiteral("bad BIN chunk"));
    QJsonParseError error;
    const QJsonDocument json = QJsonDocument::fromJson(bytes.mid(20, jsonLength), &error);
    if (!json.isObject())
        return bad(error.errorString());
    problem->clear();
    return json.object();
}

void collectExtensionNames(const QJsonValue& value, QSet<QString>& used) {
    if (value.isArray()) {
        for (const QJsonValue& item : value.toArray())
            collectExtensionNames(item, used);
    } else if (value.isObject()) {
        const QJsonObject o = value.toObject();
        for (auto it = o.begin(); it != o.end(); ++it) {
            if (it.key() == QLatin1String("extensions"))
                for (const QString& name : it.value().toObject().keys())
                    used.insert(name);
            collectExtensionNames(it.value(), used);
        }
    }
}

/// The box of all `v x y z` records of an OBJ file's text.
Eigen::AlignedBox3d objVertexBounds(const QByteArray& text) {
    Eigen::AlignedBox3d box;
    for (const QByteArray& line : text.split('\n')) {
        if (!line.startsWith("v "))
            continue;
        const QList<QByteArray> f = line.simplified().split(' ');
        if (f.size() >= 4)
            box.extend(Eigen::Vector3d(f[1].toDouble(), f[2].toDouble(), f[3].toDouble()));
    }
    return box;
}

bool near(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b, double tolerance) {
    return (a.min() - b.min()).norm() < tolerance && (a.max() - b.max()).norm() < tolerance;
}

} // namespace

class TestExport : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void formats_data();
    void formats();
    void objMaterialColours();
    void linesInObjAndGlb();
    void linesRefusedWhereUnsupported();
    void glbIsInMetresAndYUp();
    void scaleOption();
    void large3dsIsSplit();
    void large3dsIsSplitAtTriangles();
    void formatFromExtensionAndErrors();
    void overwritesAtomicallyAndLeavesNoTemporaries();
    void documentIsUntouched();
    void glbColoursAreLinearWithAlpha();
    void glbNamesOnlyUsedExtensions();
    void objHasOneObjectPerPart();
    void upAxisOption();
    void x3dIsInMetresWithoutEmptyTextures();

private:
    QString example(const QString& name) const {
        return qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
               QStringLiteral("/resources/examples/") + name;
    }

    QTemporaryDir tmp_;
    model::Document doc_;
    qint64 hoopVertices_ = 0;
    qint64 hoopTriangles_ = 0;
    qint64 strings_ = 0;
    qint64 ropes_ = 0;
};

void TestExport::initTestCase() {
    QVERIFY(tmp_.isValid());
    QString error;
    QVERIFY2(doc_.load(example(QStringLiteral("hyperboloid.sculpt")), &error), qPrintable(error));
    for (const model::Hoop& hoop : doc_.hoops()) {
        hoopVertices_ += doc_.solid(hoop.id).mesh().vertexCount();
        hoopTriangles_ += doc_.solid(hoop.id).mesh().triangleCount();
    }
    for (const model::Stringing& s : doc_.stringings())
        strings_ += doc_.strings(s.id).size();
    for (const model::Hook& hook : doc_.hooks())
        ropes_ += hook.kind == model::HookKind::Rope ? 1 : 0;
    QVERIFY(hoopTriangles_ > 1000);
    QVERIFY(strings_ > 10);
    QVERIFY(ropes_ > 0);
}

void TestExport::formats_data() {
    QTest::addColumn<QString>("format");
    QTest::addColumn<bool>("tubes");
    for (const char* format : {"obj", "stl", "ply", "ply-ascii", "glb", "3ds", "x3d"}) {
        QTest::newRow(qPrintable(QStringLiteral("%1 hoops only").arg(format)))
            << QString::fromLatin1(format) << false;
        QTest::newRow(qPrintable(QStringLiteral("%1 with tubes").arg(format)))
            << QString::fromLatin1(format) << true;
    }
}

void TestExport::formats() {
    QFETCH(QString, format);
    QFETCH(bool, tubes);
    const QString extension = format == QLatin1String("ply-ascii") ? QStringLiteral("ply") : format;
    const QString path =
        tmp_.filePath(QStringLiteral("%1_%2.%3").arg(tubes ? "tubes" : "hoops", format, extension));
    interchange::ExportOptions options;
    options.format = interchange::formatFromName(format);
    QVERIFY(options.format);
    options.strings = tubes ? interchange::StringsAs::Tubes : interchange::StringsAs::None;
    QString error;
    QVERIFY2(interchange::exportDocument(doc_, options, path, &error), qPrintable(error));
    QVERIFY(QFileInfo(path).size() > 0);

    const Counts c = readBack(extension, path);
    const qint64 tubeCount = tubes ? strings_ + ropes_ : 0;
    const qint64 triangles = hoopTriangles_ + tubeCount * qint64(interchange::tubeTriangleCount(6));
    const qint64 vertices = hoopVertices_ + tubeCount * qint64(interchange::tubeVertexCount(6));
    QCOMPARE(c.polys, triangles);
    QCOMPARE(c.lines, qint64(0));
    // STL is a triangle soup (read without merging); vtkOBJReader makes a point per corner when
    // the file has normals; the others keep the exported vertices.
    if (extension == QLatin1String("stl") || extension == QLatin1String("obj"))
        QCOMPARE(c.points, 3 * triangles);
    else
        QCOMPARE(c.points, vertices);

    // Colours: ASCII PLY per vertex (the first vertex is the first hoop's; binary PLY has none),
    // 3DS and X3D per material.
    const QColor firstHoop = doc_.hoops().front().colour;
    if (format == QLatin1String("ply"))
        QVERIFY(c.colours.empty());
    if (format == QLatin1String("ply-ascii")) {
        QCOMPARE(c.colours.size(), std::size_t(1));
        QVERIFY(sameColour(c.colours.front(), firstHoop));
    }
    if (extension == QLatin1String("3ds") || extension == QLatin1String("x3d")) {
        const std::size_t parts = doc_.hoops().size() + (tubes ? doc_.stringings().size() + 1 : 0);
        QCOMPARE(c.colours.size(), parts);
        for (std::size_t h = 0; h < doc_.hoops().size(); ++h)
            QVERIFY2(std::any_of(c.colours.begin(), c.colours.end(),
                                 [&](const QColor& col) {
                                     return sameColour(col, doc_.hoops()[h].colour);
                                 }),
                     qPrintable(doc_.hoops()[h].colour.name()));
        if (tubes) {
            const QColor stringColour = doc_.stringings().front().colour;
            QVERIFY(std::any_of(c.colours.begin(), c.colours.end(),
                                [&](const QColor& col) { return sameColour(col, stringColour); }));
        }
    }
    // World coordinates: the file's bounds are the document's (glTF: metres; glTF, X3D: y-up).
    {
        const interchange::ExportFormatInfo& info = interchange::formatInfo(*options.format);
        const Eigen::AlignedBox3d expected =
            inFile(tubes ? doc_.bounds() : hoopBounds(doc_), info.yUp, info.defaultScale);
        const double tolerance = 0.5 * info.defaultScale;
        QVERIFY2((c.bounds.min() - expected.min()).norm() < tolerance &&
                     (c.bounds.max() - expected.max()).norm() < tolerance,
                 qPrintable(QStringLiteral("%1 %2 %3")
                                .arg(c.bounds.min().x())
                                .arg(c.bounds.min().y())
                                .arg(c.bounds.min().z())));
    }
}

void TestExport::objMaterialColours() {
    const QString path = tmp_.filePath(QStringLiteral("colours.obj"));
    QString error;
    QVERIFY2(interchange::exportDocument(doc_, {}, path, &error), qPrintable(error));
    const QString mtlPath = tmp_.filePath(QStringLiteral("colours.mtl"));
    QVERIFY(QFileInfo::exists(mtlPath));
    const QString obj = QString::fromUtf8(readFile(path));
    QVERIFY(obj.contains(QStringLiteral("mtllib colours.mtl")));
    // newmtl NAME ... Kd r g b
    const QString mtl = QString::fromUtf8(readFile(mtlPath));
    QMap<QString, QColor> kd;
    QString current;
    for (const QString& raw : mtl.split(QLatin1Char('\n'))) {
        const QStringList f = raw.trimmed().split(QLatin1Char(' '), Qt::SkipEmptyParts);
        if (f.size() >= 2 && f[0] == QLatin1String("newmtl"))
            current = f[1];
        if (f.size() >= 4 && f[0] == QLatin1String("Kd"))
            kd[current] = QColor::fromRgbF(f[1].toFloat(), f[2].toFloat(), f[3].toFloat());
    }
    for (const model::Hoop& hoop : doc_.hoops()) {
        const QString prefix = QStringLiteral("hoop_%1").arg(hoop.id.value);
        auto it = std::find_if(kd.keyValueBegin(), kd.keyValueEnd(), [&](const auto& kv) {
            return kv.first.startsWith(prefix + QLatin1Char('_')) ||
                   kv.first == prefix + QStringLiteral("_material");
        });
        QVERIFY2(it != kd.keyValueEnd(), qPrintable(prefix));
        QVERIFY2(sameColour((*it).second, hoop.colour),
                 qPrintable((*it).second.name() + " vs " + hoop.colour.name()));
        QVERIFY(obj.contains(QStringLiteral("usemtl ") + (*it).first));
    }
    for (const model::Stringing& s : doc_.stringings()) {
        const QString prefix = QStringLiteral("stringing_%1").arg(s.id.value);
        auto it = std::find_if(kd.keyValueBegin(), kd.keyValueEnd(),
                               [&](const auto& kv) { return kv.first.startsWith(prefix); });
        QVERIFY2(it != kd.keyValueEnd(), qPrintable(prefix));
        QVERIFY(sameColour((*it).second, s.colour));
    }
}

void TestExport::linesInObjAndGlb() {
    interchange::ExportOptions options;
    options.strings = interchange::StringsAs::Lines;
    QString error;
    for (const QString& ext : {QStringLiteral("obj"), QStringLiteral("glb")}) {
        const QString path = tmp_.filePath(QStringLiteral("lines.") + ext);
        QVERIFY2(interchange::exportDocument(doc_, options, path, &error), qPrintable(error));
        const Counts c = readBack(ext, path);
        QCOMPARE(c.polys, hoopTriangles_);
        if (ext == QLatin1String("glb")) {
            QCOMPARE(c.lines, strings_ + ropes_);
        } else {
            // vtkOBJReader drops "l" records once faces carry normals: count them in the text.
            const QList<QByteArray> records = readFile(path).split('\n');
            const auto lines =
                std::count_if(records.begin(), records.end(),
                              [](const QByteArray& r) { return r.startsWith("l "); });
            QCOMPARE(qint64(lines), strings_ + ropes_);
        }
    }
}

void TestExport::linesRefusedWhereUnsupported() {
    interchange::ExportOptions options;
    options.strings = interchange::StringsAs::Lines;
    for (const char* ext : {"stl", "ply", "3ds", "x3d"}) { // (ply-ascii has no lines either)
        const QString path = tmp_.filePath(QStringLiteral("refused.") + QLatin1String(ext));
        QString error;
        QVERIFY(!interchange::exportDocument(doc_, options, path, &error));
        QVERIFY2(error.contains(QStringLiteral("cannot hold lines")), qPrintable(error));
        QVERIFY(isOneLine(error));
        QVERIFY(!QFileInfo::exists(path));
    }
}

void TestExport::glbIsInMetresAndYUp() {
    const QString path = tmp_.filePath(QStringLiteral("metres.glb"));
    interchange::ExportOptions options;
    options.strings = interchange::StringsAs::None;
    QString error;
    QVERIFY2(interchange::exportDocument(doc_, options, path, &error), qPrintable(error));
    const Counts c = readGlb(path);
    const Eigen::AlignedBox3d doc = hoopBounds(doc_);
    // glTF: metres, y up: (x, y, z)_file = (x, z, -y)_document / 1000.
    const Eigen::Vector3d expectedMin(doc.min().x(), doc.min().z(), -doc.max().y());
    const Eigen::Vector3d expectedMax(doc.max().x(), doc.max().z(), -doc.min().y());
    QVERIFY2((c.bounds.min() * 1000.0 - expectedMin).norm() < 0.5,
             qPrintable(QString::number(c.bounds.min().y())));
    QVERIFY((c.bounds.max() * 1000.0 - expectedMax).norm() < 0.5);
}

void TestExport::scaleOption() {
    const QString path = tmp_.filePath(QStringLiteral("scaled.stl"));
    interchange::ExportOptions options;
    options.strings = interchange::StringsAs::None;
    options.scale = 0.1; // centimetres
    QString error;
    QVERIFY2(interchange::exportDocument(doc_, options, path, &error), qPrintable(error));
    const Counts c = readStl(path);
    QVERIFY((c.bounds.max() * 10.0 - hoopBounds(doc_).max()).norm() < 0.5);
    options.scale = -1.0;
    QVERIFY(!interchange::exportDocument(doc_, options, path, &error));
    QVERIFY2(error.contains(QStringLiteral("scale")), qPrintable(error));
}

void TestExport::large3dsIsSplit() {
    // 3DS counts vertices with 16 bits: a part with more is split into several meshes.
    model::Document big;
    QString error;
    QVERIFY2(big.load(example(QStringLiteral("large.sculpt")), &error), qPrintable(error));
    qint64 triangles = 0;
    for (const model::Hoop& hoop : big.hoops())
        triangles += big.solid(hoop.id).mesh().triangleCount();
    qint64 strings = 0;
    for (const model::Stringing& s : big.stringings())
        strings += big.strings(s.id).size();
    qint64 ropes = 0;
    for (const model::Hook& hook : big.hooks())
        ropes += hook.kind == model::HookKind::Rope ? 1 : 0;
    const QString path = tmp_.filePath(QStringLiteral("large.3ds"));
    QVERIFY2(interchange::exportDocument(big, {}, path, &error), qPrintable(error));
    const Counts c = read3ds(path);
    QCOMPARE(c.polys, triangles + (strings + ropes) * qint64(interchange::tubeTriangleCount(6)));
}

void TestExport::large3dsIsSplitAtTriangles() {
    // 3DS counts faces with 16 bits too: a part with fewer than 65,536 vertices but more
    // triangles is split as well (issue #18: docs/INTERCHANGE.md said vertices only).
    model::Document doc;
    std::size_t vertices = 0, triangles = 0;
    for (const double tolerance : {0.004, 0.002, 0.001, 0.0005, 0.00025}) {
        model::DocumentData data;
        model::Hoop hoop = testbuild::circle(200.0, model::Vec3(0, 0, 100));
        hoop.id = model::HoopId(data.nextId++);
        hoop.shape.profile.kind = sweep::ProfileSpec::Kind::Circle;
        hoop.shape.profile.width = 10.0;
        hoop.shape.profile.segments = 64;
        hoop.shape.sweep.chordTolerance = tolerance;
        data.hoops.push_back(hoop);
        doc.reset(data);
        const sweep::TriangleMesh& mesh = doc.solid(hoop.id).mesh();
        vertices = mesh.vertexCount();
        triangles = mesh.triangleCount();
        if (triangles > 65535)
            break;
    }
    QVERIFY2(vertices <= 65535 && triangles > 65535,
             qPrintable(QStringLiteral("%1 vertices, %2 triangles").arg(vertices).arg(triangles)));
    const QString path = tmp_.filePath(QStringLiteral("many_triangles.3ds"));
    interchange::ExportOptions options;
    options.strings = interchange::StringsAs::None;
    QString error;
    QVERIFY2(interchange::exportDocument(doc, options, path, &error), qPrintable(error));
    const Counts c = read3ds(path);
    QCOMPARE(c.polys, qint64(triangles));
    QVERIFY2(c.colours.size() >= 2, qPrintable(QString::number(c.colours.size()))); // meshes
}

void TestExport::formatFromExtensionAndErrors() {
    QCOMPARE(interchange::formatFromPath(QStringLiteral("/a/b.OBJ")),
             std::optional(interchange::ExportFormat::Obj));
    QCOMPARE(interchange::formatFromName(QStringLiteral("gltf")),
             std::optional(interchange::ExportFormat::Glb));
    QVERIFY(!interchange::formatFromPath(QStringLiteral("/a/b.docx")));
    QString error;
    QVERIFY(
        !interchange::exportDocument(doc_, {}, tmp_.filePath(QStringLiteral("x.docx")), &error));
    QVERIFY2(error.contains(QStringLiteral("cannot tell the format")), qPrintable(error));
    QVERIFY(isOneLine(error));
    // A format option overrides the extension.
    interchange::ExportOptions options;
    options.format = interchange::ExportFormat::Stl;
    options.strings = interchange::StringsAs::None;
    const QString odd = tmp_.filePath(QStringLiteral("model.mesh"));
    QVERIFY2(interchange::exportDocument(doc_, options, odd, &error), qPrintable(error));
    QCOMPARE(readStl(odd).polys, hoopTriangles_);
    // Folder missing, a file where the folder should be, the target a folder.
    const QString missing = tmp_.filePath(QStringLiteral("no/such/folder/x.obj"));
    QVERIFY(!interchange::exportDocument(doc_, {}, missing, &error));
    QVERIFY2(error.contains(QStringLiteral("does not exist")), qPrintable(error));
    QVERIFY(isOneLine(error));
    QVERIFY(!interchange::exportDocument(doc_, {}, odd + QStringLiteral("/x.obj"), &error));
    QVERIFY(isOneLine(error));
    QVERIFY(QDir(tmp_.path()).mkpath(QStringLiteral("adir.stl")));
    QVERIFY(
        !interchange::exportDocument(doc_, {}, tmp_.filePath(QStringLiteral("adir.stl")), &error));
    QVERIFY2(error.contains(QStringLiteral("folder")), qPrintable(error));
    // An empty sculpture: nothing to write, said so, no file.
    model::Document empty;
    const QString nothing = tmp_.filePath(QStringLiteral("empty.stl"));
    QVERIFY(!interchange::exportDocument(empty, {}, nothing, &error));
    QVERIFY2(error.contains(QStringLiteral("nothing to export")), qPrintable(error));
    QVERIFY(!QFileInfo::exists(nothing));
    options = {};
    options.tubes.sides = 2;
    QVERIFY(!interchange::exportDocument(doc_, options, tmp_.filePath(QStringLiteral("y.obj")),
                                         &error));
    QVERIFY2(error.contains(QStringLiteral("sides")), qPrintable(error));
}

void TestExport::overwritesAtomicallyAndLeavesNoTemporaries() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("over.ply"));
    QVERIFY(writeFile(path, "old contents"));
    QString error;
    QVERIFY2(interchange::exportDocument(doc_, {}, path, &error), qPrintable(error));
    QVERIFY(readFile(path).startsWith("ply"));
    // Only the target is left: the staging folder is gone.
    QCOMPARE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot),
             QStringList{QStringLiteral("over.ply")});
    // A refused export leaves the old file as it was.
    interchange::ExportOptions options;
    options.strings = interchange::StringsAs::Lines;
    const QByteArray before = readFile(path);
    QVERIFY(!interchange::exportDocument(doc_, options, path, &error));
    QCOMPARE(readFile(path), before);
}

void TestExport::documentIsUntouched() {
    model::Document doc;
    QString error;
    QVERIFY(doc.load(example(QStringLiteral("gabo_s.sculpt")), &error));
    const QString before = tmp_.filePath(QStringLiteral("before.sculpt"));
    const QString after = tmp_.filePath(QStringLiteral("after.sculpt"));
    QVERIFY(doc.save(before, &error));
    QSignalSpy changed(&doc, &model::Document::hoopGeometryChanged);
    QSignalSpy reset(&doc, &model::Document::documentReset);
    for (const char* ext : {"obj", "stl", "ply", "glb", "3ds", "x3d"})
        QVERIFY2(
            interchange::exportDocument(
                doc, {}, tmp_.filePath(QStringLiteral("untouched.") + QLatin1String(ext)), &error),
            qPrintable(error));
    QVERIFY(!interchange::exportDocument(doc, {}, tmp_.filePath(QStringLiteral("nowhere/x.obj")),
                                         &error));
    QCOMPARE(changed.count(), 0);
    QCOMPARE(reset.count(), 0);
    QCOMPARE(doc.undoStack().count(), 0);
    QVERIFY(doc.save(after, &error));
    QCOMPARE(readFile(after), readFile(before));
}

void TestExport::glbColoursAreLinearWithAlpha() {
    // Issue #18: glTF's baseColorFactor is linear; #b5893c is 0.4621, 0.2502, 0.0452 there.
    QVERIFY(std::abs(interchange::srgbToLinear(0xb5 / 255.0) - 0.4621) < 1e-4);
    QVERIFY(std::abs(interchange::srgbToLinear(0x89 / 255.0) - 0.2502) < 1e-4);
    QVERIFY(std::abs(interchange::srgbToLinear(0x3c / 255.0) - 0.0452) < 1e-4);
    QCOMPARE(interchange::srgbToLinear(0.0), 0.0);
    QVERIFY(std::abs(interchange::srgbToLinear(1.0) - 1.0) < 1e-12);

    model::Document doc;
    QString error;
    QVERIFY2(doc.load(example(QStringLiteral("hyperboloid.sculpt")), &error), qPrintable(error));
    const model::Hoop first = doc.hoops().front();
    doc.setHoopAppearance(first.id, first.name, QColor(0xb5, 0x89, 0x3c, 128)); // translucent
    const QString path = tmp_.filePath(QStringLiteral("linear.glb"));
    QVERIFY2(interchange::exportDocument(doc, {}, path, &error), qPrintable(error));
    QString problem;
    const QJsonObject root = glbJson(readFile(path), &problem);
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    const QJsonArray materials = root.value(QLatin1String("materials")).toArray();
    QVERIFY(materials.size() >= qsizetype(doc.hoops().size() + doc.stringings().size()));
    int checked = 0;
    auto check = [&](const QString& prefix, const QColor& colour) {
        for (const QJsonValue& m : materials) {
            const QJsonObject material = m.toObject();
            if (!material.value(QLatin1String("name")).toString().startsWith(prefix))
                continue;
            const QJsonArray f = material.value(QLatin1String("pbrMetallicRoughness"))
                                     .toObject()
                                     .value(QLatin1String("baseColorFactor"))
                                     .toArray();
            QCOMPARE(f.size(), 4);
            const double expected[4] = {interchange::srgbToLinear(colour.redF()),
                                        interchange::srgbToLinear(colour.greenF()),
                                        interchange::srgbToLinear(colour.blueF()), colour.alphaF()};
            for (int k = 0; k < 4; ++k)
                QVERIFY2(std::abs(f[k].toDouble() - expected[k]) < 1e-4,
                         qPrintable(
                             QStringLiteral("%1[%2] %3").arg(prefix).arg(k).arg(f[k].toDouble())));
            // Translucent colours blend; opaque ones are OPAQUE (the default).
            QCOMPARE(material.value(QLatin1String("alphaMode")).toString(QStringLiteral("OPAQUE")),
                     colour.alphaF() < 1.0 ? QStringLiteral("BLEND") : QStringLiteral("OPAQUE"));
            ++checked;
            return;
        }
        QFAIL(qPrintable(QStringLiteral("no material for ") + prefix));
    };
    for (const model::Hoop& hoop : doc.hoops())
        check(QStringLiteral("hoop_%1_").arg(hoop.id.value), hoop.colour);
    for (const model::Stringing& s : doc.stringings())
        check(QStringLiteral("stringing_%1").arg(s.id.value), s.colour);
    QCOMPARE(checked, int(doc.hoops().size() + doc.stringings().size()));
    QVERIFY(doc.hoops().front().colour.alphaF() < 0.6);
    // What the issue saw: not the sRGB value as is.
    const QJsonArray f = materials[0]
                             .toObject()
                             .value(QLatin1String("pbrMetallicRoughness"))
                             .toObject()
                             .value(QLatin1String("baseColorFactor"))
                             .toArray();
    QVERIFY(std::abs(f[0].toDouble() - 0.7098) > 0.1);
    // OBJ keeps the alpha too, as the MTL's dissolve (`d`) of that part's material.
    const QString obj = tmp_.filePath(QStringLiteral("alpha.obj"));
    QVERIFY2(interchange::exportDocument(doc, {}, obj, &error), qPrintable(error));
    const QList<QByteArray> mtl = readFile(tmp_.filePath(QStringLiteral("alpha.mtl"))).split('\n');
    QStringList dissolve;
    QString current;
    for (const QByteArray& raw : mtl) {
        const QList<QByteArray> f = raw.simplified().split(' ');
        if (f.size() >= 2 && f[0] == "newmtl")
            current = QString::fromUtf8(f[1]);
        if (f.size() >= 2 && f[0] == "d")
            dissolve << current + QLatin1Char('=') + QString::number(f[1].toDouble(), 'f', 2);
    }
    const QString prefix = QStringLiteral("hoop_%1_").arg(first.id.value);
    QVERIFY2(std::any_of(dissolve.begin(), dissolve.end(),
                         [&](const QString& d) {
                             return d.startsWith(prefix) && d.endsWith(QStringLiteral("=0.50"));
                         }),
             qPrintable(dissolve.join(' ')));
    QVERIFY2(dissolve.contains(QStringLiteral("hook_strings_material=1.00")),
             qPrintable(dissolve.join(' ')));
    // VTK still reads the rewritten file.
    QCOMPARE(readGlb(path).polys,
             hoopTriangles_ + (strings_ + ropes_) * qint64(interchange::tubeTriangleCount(6)));
}

void TestExport::glbNamesOnlyUsedExtensions() {
    // glTF 2.0 §3.12: extensionsUsed lists what the file uses; a validator reports the rest
    // (Assimp 5.2 named KHR_materials_volume and FB_ngon_encoding in every file).
    for (const interchange::StringsAs strings :
         {interchange::StringsAs::Tubes, interchange::StringsAs::Lines}) {
        interchange::ExportOptions options;
        options.strings = strings;
        const QString path = tmp_.filePath(QStringLiteral("extensions.glb"));
        QString error;
        QVERIFY2(interchange::exportDocument(doc_, options, path, &error), qPrintable(error));
        QString problem;
        const QJsonObject root = glbJson(readFile(path), &problem);
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
        QCOMPARE(root.value(QLatin1String("asset")).toObject().value("version").toString(),
                 QStringLiteral("2.0"));
        QSet<QString> used;
        collectExtensionNames(root, used);
        QStringList declared;
        for (const QJsonValue& name : root.value(QLatin1String("extensionsUsed")).toArray())
            declared << name.toString();
        for (const QString& name : declared)
            QVERIFY2(used.contains(name), qPrintable(name + QStringLiteral(" declared, unused")));
        for (const QString& name : used)
            QVERIFY2(declared.contains(name),
                     qPrintable(name + QStringLiteral(" used, undeclared")));
        for (const QJsonValue& name : root.value(QLatin1String("extensionsRequired")).toArray())
            QVERIFY(declared.contains(name.toString()));
        QVERIFY(!declared.contains(QStringLiteral("KHR_materials_volume")));
        QVERIFY(!declared.contains(QStringLiteral("FB_ngon_encoding")));
        // Every accessor's bufferView and every bufferView's buffer exist (validator basics).
        const QJsonArray views = root.value(QLatin1String("bufferViews")).toArray();
        const QJsonArray buffers = root.value(QLatin1String("buffers")).toArray();
        QCOMPARE(buffers.size(), 1);
        for (const QJsonValue& a : root.value(QLatin1String("accessors")).toArray())
            QVERIFY(a.toObject().value(QLatin1String("bufferView")).toInt(-1) < views.size());
        for (const QJsonValue& v : views)
            QVERIFY(v.toObject().value(QLatin1String("buffer")).toInt(-1) == 0);
    }
}

void TestExport::objHasOneObjectPerPart() {
    // Issue #18: `g` groups alone make Blender merge the sculpture into one object: each part is
    // an `o` object (with its group and its own material).
    const QString path = tmp_.filePath(QStringLiteral("objects.obj"));
    QString error;
    QVERIFY2(interchange::exportDocument(doc_, {}, path, &error), qPrintable(error));
    const QList<QByteArray> lines = readFile(path).split('\n');
    QStringList objects;
    QStringList materials;
    for (qsizetype i = 0; i < lines.size(); ++i) {
        if (!lines[i].startsWith("o "))
            continue;
        const QString name = QString::fromUtf8(lines[i].mid(2).trimmed());
        objects << name;
        QVERIFY(i + 2 < lines.size());
        QCOMPARE(QString::fromUtf8(lines[i + 1].trimmed()), QStringLiteral("g ") + name);
        QVERIFY2(lines[i + 2].startsWith("usemtl "), lines[i + 2].constData());
        materials << QString::fromUtf8(lines[i + 2].mid(7).trimmed());
    }
    const qsizetype parts = qsizetype(doc_.hoops().size() + doc_.stringings().size()) + 1; // ropes
    QCOMPARE(objects.size(), parts);
    QCOMPARE(QSet<QString>(objects.begin(), objects.end()).size(), parts);
    QCOMPARE(QSet<QString>(materials.begin(), materials.end()).size(), parts);
    for (const model::Hoop& hoop : doc_.hoops())
        QVERIFY(std::any_of(objects.begin(), objects.end(), [&](const QString& o) {
            return o.startsWith(QStringLiteral("hoop_%1").arg(hoop.id.value));
        }));
    QVERIFY(objects.contains(QStringLiteral("hook_strings")));
    // VTK reads it with every triangle.
    QCOMPARE(readSimple<vtkOBJReader>(path).polys,
             hoopTriangles_ + (strings_ + ropes_) * qint64(interchange::tubeTriangleCount(6)));
}

void TestExport::upAxisOption() {
    const Eigen::AlignedBox3d world = hoopBounds(doc_);
    // The turned box differs from the world box (else the test could not tell the axes apart).
    QVERIFY(!near(inFile(world, true), world, 1.0));
    interchange::ExportOptions options;
    options.strings = interchange::StringsAs::None;
    QString error;
    // OBJ: y-up by default (Blender), z-up on request.
    const QString obj = tmp_.filePath(QStringLiteral("up.obj"));
    QVERIFY2(interchange::exportDocument(doc_, options, obj, &error), qPrintable(error));
    QVERIFY(interchange::exportsYUp(interchange::ExportFormat::Obj, options));
    QVERIFY2(near(objVertexBounds(readFile(obj)), inFile(world, true), 0.01),
             qPrintable(QString::number(objVertexBounds(readFile(obj)).max().y())));
    options.up = interchange::UpAxis::Z;
    QVERIFY2(interchange::exportDocument(doc_, options, obj, &error), qPrintable(error));
    QVERIFY(near(objVertexBounds(readFile(obj)), world, 0.01));
    // STL and PLY: z-up by default, y-up on request.
    options.up.reset();
    const QString stl = tmp_.filePath(QStringLiteral("up.stl"));
    QVERIFY2(interchange::exportDocument(doc_, options, stl, &error), qPrintable(error));
    QVERIFY(near(readStl(stl).bounds, world, 0.01));
    options.up = interchange::UpAxis::Y;
    QVERIFY2(interchange::exportDocument(doc_, options, stl, &error), qPrintable(error));
    QVERIFY(near(readStl(stl).bounds, inFile(world, true), 0.01));
    const QString ply = tmp_.filePath(QStringLiteral("up.ply"));
    QVERIFY2(interchange::exportDocument(doc_, options, ply, &error), qPrintable(error));
    QVERIFY(near(readPly(ply).bounds, inFile(world, true), 0.01));
    // glTF and X3D are y-up by spec, 3DS z-up: the other axis is refused with a clear message.
    for (const char* ext : {"glb", "x3d", "3ds"}) {
        const QString path = tmp_.filePath(QStringLiteral("refused_up.") + QLatin1String(ext));
        const bool threeDs = QLatin1String(ext) == QLatin1String("3ds");
        options.up = threeDs ? interchange::UpAxis::Y : interchange::UpAxis::Z;
        QVERIFY(!interchange::exportDocument(doc_, options, path, &error));
        QVERIFY2(error.contains(QStringLiteral("OBJ, STL and PLY only")), qPrintable(error));
        QVERIFY(isOneLine(error));
        QVERIFY(!QFileInfo::exists(path));
    }
    options.up = interchange::UpAxis::Y;
    QVERIFY2(
        interchange::exportDocument(doc_, options, tmp_.filePath(QStringLiteral("y.glb")), &error),
        qPrintable(error));
    QCOMPARE(interchange::upAxisFromName(QStringLiteral("Y")),
             std::optional(interchange::UpAxis::Y));
    QCOMPARE(interchange::upAxisFromName(QStringLiteral("z")),
             std::optional(interchange::UpAxis::Z));
    QVERIFY(!interchange::upAxisFromName(QStringLiteral("x")));
}

void TestExport::x3dIsInMetresWithoutEmptyTextures() {
    // X3D lengths are metres (X3D 19775-1, 4.3.6): written in metres by default; at another scale
    // a UNIT statement says what the file unit is. No <ImageTexture/> without a url.
    interchange::ExportOptions options;
    options.strings = interchange::StringsAs::None;
    const QString path = tmp_.filePath(QStringLiteral("metres.x3d"));
    QString error;
    QVERIFY2(interchange::exportDocument(doc_, options, path, &error), qPrintable(error));
    const QByteArray text = readFile(path);
    QVERIFY(!text.contains("ImageTexture"));
    QVERIFY(!text.contains("<unit"));
    const Counts c = readX3d(path);
    QCOMPARE(c.polys, hoopTriangles_);
    QVERIFY2(near(c.bounds, inFile(hoopBounds(doc_), true, 0.001), 0.0005),
             qPrintable(QString::number(c.bounds.max().x())));
    options.scale = 1.0; // millimetres: said in the head
    QVERIFY2(interchange::exportDocument(doc_, options, path, &error), qPrintable(error));
    QXmlStreamReader xml(readFile(path));
    bool inHead = false;
    bool unit = false;
    while (!xml.atEnd()) {
        const auto token = xml.readNext();
        if (token == QXmlStreamReader::StartElement && xml.name() == QLatin1String("head"))
            inHead = true;
        if (token == QXmlStreamReader::EndElement && xml.name() == QLatin1String("head"))
            inHead = false;
        if (token == QXmlStreamReader::StartElement && xml.name() == QLatin1String("unit")) {
            QVERIFY(inHead);
            QCOMPARE(xml.attributes().value(QLatin1String("category")).toString(),
                     QStringLiteral("length"));
            QCOMPARE(xml.attributes().value(QLatin1String("conversionFactor")).toDouble(), 0.001);
            unit = true;
        }
    }
    QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
    QVERIFY(unit);
    QVERIFY(near(readX3d(path).bounds, inFile(hoopBounds(doc_), true, 1.0), 0.5));
}

QTEST_GUILESS_MAIN(TestExport)
#include "tst_export.moc"
