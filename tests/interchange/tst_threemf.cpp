// 3MF export (issue #18), read back with lib3mf's reader — the 3MF Consortium's library, not the
// exporter's code path: one mesh object (and build item) per hoop in millimetres with the hoop's
// name and colour (base material, alpha kept), vertex and triangle counts of the hoop's surface,
// the pose applied, the volume computed from the triangles within 0.5 % of sweep's mass
// properties, every object closed and consistently oriented; strings as tubes; units from the
// scale; cancel through the progress callback; bad options refused with one line and no file;
// `stringsculpt-cli export --format 3mf`.
#include "Builders.h"
#include "CliProcess.h"
#include "InterchangeTestSupport.h"

#include <interchange/Export.h>
#include <interchange/MeshCheck.h>

#include <Model/COM/NMR_DLLInterfaces.h>

#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QtTest>

#include <array>
#include <cmath>
#include <map>
#include <numbers>

using namespace testsupport;

namespace {

/// One lib3mf instance, released at the end of its scope.
struct Handle {
    NMR::PLib3MFBase* p = nullptr;
    Handle() = default;
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    ~Handle() {
        if (p)
            NMR::lib3mf_release(p);
    }
};

struct Object {
    QString name;
    QString partNumber;
    bool hasColour = false;
    QColor colour;
    bool manifold = false; // lib3mf's own check
    std::vector<Eigen::Vector3d> vertices;
    std::vector<std::array<DWORD, 3>> triangles;
};

struct ThreeMf {
    bool read = false;
    QString error;
    DWORD unit = 99;
    std::vector<Object> objects;
    int buildItems = 0;
    int buildItemsWithTransform = 0;
};

QString utf8Name(NMR::PLib3MFBase* object, bool partNumber) {
    ULONG needed = 0;
    auto get = partNumber ? NMR::lib3mf_object_getpartnumberutf8 : NMR::lib3mf_object_getnameutf8;
    if (get(object, nullptr, 0, &needed) != LIB3MF_OK)
        return {};
    QByteArray buffer(int(needed) + 1, '\0');
    if (get(object, buffer.data(), ULONG(buffer.size()), &needed) != LIB3MF_OK)
        return {};
    return QString::fromUtf8(buffer.constData());
}

ThreeMf readThreeMf(const QString& path) {
    ThreeMf file;
    Handle model;
    if (NMR::lib3mf_createmodel(&model.p) != LIB3MF_OK)
        return file;
    Handle reader;
    if (NMR::lib3mf_model_queryreader(model.p, "3mf", &reader.p) != LIB3MF_OK)
        return file;
    if (NMR::lib3mf_reader_readfromfileutf8(reader.p, QFile::encodeName(path).constData()) !=
        LIB3MF_OK) {
        DWORD code = 0;
        LPCSTR message = nullptr;
        NMR::lib3mf_getlasterror(reader.p, &code, &message);
        file.error = message ? QString::fromUtf8(message) : QStringLiteral("unreadable");
        return file;
    }
    NMR::lib3mf_model_getunit(model.p, &file.unit);

    Handle meshes;
    NMR::lib3mf_model_getmeshobjects(model.p, &meshes.p);
    BOOL more = false;
    while (NMR::lib3mf_resourceiterator_movenext(meshes.p, &more) == LIB3MF_OK && more) {
        NMR::PLib3MFBase* mesh = nullptr; // borrowed from the iterator: not released
        NMR::lib3mf_resourceiterator_getcurrent(meshes.p, &mesh);
        Object o;
        o.name = utf8Name(mesh, false);
        o.partNumber = utf8Name(mesh, true);
        DWORD vertexCount = 0, triangleCount = 0;
        NMR::lib3mf_meshobject_getvertexcount(mesh, &vertexCount);
        NMR::lib3mf_meshobject_gettrianglecount(mesh, &triangleCount);
        std::vector<NMR::MODELMESHVERTEX> vertices(vertexCount);
        std::vector<NMR::MODELMESHTRIANGLE> triangles(triangleCount);
        if (vertexCount > 0)
            NMR::lib3mf_meshobject_getvertices(mesh, vertices.data(), vertexCount, nullptr);
        if (triangleCount > 0)
            NMR::lib3mf_meshobject_gettriangleindices(mesh, triangles.data(), triangleCount,
                                                      nullptr);
        for (const NMR::MODELMESHVERTEX& v : vertices)
            o.vertices.emplace_back(v.m_fPosition[0], v.m_fPosition[1], v.m_fPosition[2]);
        for (const NMR::MODELMESHTRIANGLE& t : triangles)
            o.triangles.push_back({t.m_nIndices[0], t.m_nIndices[1], t.m_nIndices[2]});
        BOOL manifold = false;
        NMR::lib3mf_meshobject_ismanifoldandoriented(mesh, &manifold);
        o.manifold = manifold;

        Handle property;
        NMR::eModelPropertyType type = NMR::MODELPROPERTYTYPE_NONE;
        if (NMR::lib3mf_object_createdefaultpropertyhandler(mesh, &property.p) == LIB3MF_OK &&
            NMR::lib3mf_defaultpropertyhandler_getpropertytype(property.p, &type) == LIB3MF_OK &&
            type == NMR::MODELPROPERTYTYPE_BASEMATERIALS) {
            DWORD group = 0, index = 0;
            Handle material;
            BYTE r = 0, g = 0, b = 0, a = 0;
            if (NMR::lib3mf_defaultpropertyhandler_getbasematerial(property.p, &group, &index) ==
                    LIB3MF_OK &&
                NMR::lib3mf_model_getbasematerialbyid(model.p, group, &material.p) == LIB3MF_OK &&
                NMR::lib3mf_basematerial_getdisplaycolor(material.p, index, &r, &g, &b, &a) ==
                    LIB3MF_OK) {
                o.hasColour = true;
                o.colour = QColor(r, g, b, a);
            }
        }
        file.objects.push_back(std::move(o));
    }

    Handle items;
    NMR::lib3mf_model_getbuilditems(model.p, &items.p);
    while (NMR::lib3mf_builditemiterator_movenext(items.p, &more) == LIB3MF_OK && more) {
        NMR::PLib3MFBase* item = nullptr;
        NMR::lib3mf_builditemiterator_getcurrent(items.p, &item);
        ++file.buildItems;
        BOOL transformed = false;
        NMR::lib3mf_builditem_hasobjecttransform(item, &transformed);
        file.buildItemsWithTransform += transformed ? 1 : 0;
    }
    file.read = true;
    return file;
}

/// The volume the triangles enclose (divergence theorem), in the file's units cubed.
double volume(const Object& o) {
    double v = 0.0;
    for (const auto& t : o.triangles)
        v += o.vertices[t[0]].dot(o.vertices[t[1]].cross(o.vertices[t[2]])) / 6.0;
    return v;
}

/// Every edge used by exactly two triangles, once in each direction: closed and oriented.
bool closedAndOriented(const Object& o) {
    std::map<std::pair<DWORD, DWORD>, int> directed;
    for (const auto& t : o.triangles)
        for (int c = 0; c < 3; ++c)
            ++directed[{t[c], t[(c + 1) % 3]}];
    for (const auto& [edge, count] : directed) {
        if (count != 1)
            return false;
        const auto back = directed.find({edge.second, edge.first});
        if (back == directed.end() || back->second != 1)
            return false;
    }
    return !o.triangles.empty();
}

Eigen::AlignedBox3d bounds(const Object& o) {
    Eigen::AlignedBox3d box;
    for (const Eigen::Vector3d& v : o.vertices)
        box.extend(v);
    return box;
}

/// The hoop's mesh with its pose applied: what the file must hold, in mm.
Eigen::AlignedBox3d worldBounds(const model::Document& doc, model::HoopId id) {
    const sweep::TriangleMesh& mesh = doc.solid(id).mesh();
    const Eigen::Isometry3d pose = doc.hoopTransform(id);
    Eigen::AlignedBox3d box;
    for (std::size_t v = 0; v < mesh.vertexCount(); ++v)
        box.extend(pose * Eigen::Vector3d(mesh.positions[3 * v], mesh.positions[3 * v + 1],
                                          mesh.positions[3 * v + 2]));
    return box;
}

bool near(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b, double tolerance) {
    return (a.min() - b.min()).norm() < tolerance && (a.max() - b.max()).norm() < tolerance;
}

QStringList entries(const QString& folder) {
    return QDir(folder).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot);
}

QString example(const QString& name) {
    return qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
           QStringLiteral("/resources/examples/") + name;
}

} // namespace

class TestThreeMf : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void formatTable();
    void oneObjectPerHoop();
    void stringsAsTubes();
    void unitFollowsScale();
    void meshPartsAndOpenHoops();
    void cancelLeavesNoFile();
    void badOptionsRefused();
    void cli();

private:
    QTemporaryDir tmp_;
    model::Document doc_; // three rings of their own colours, turned and moved, one translucent
    std::vector<model::HoopId> hoops_;
};

void TestThreeMf::initTestCase() {
    QVERIFY(tmp_.isValid());
    const Eigen::Quaterniond tilted(Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 2, 0).normalized()));
    hoops_.push_back(testbuild::addHoop(doc_, testbuild::ring(QStringLiteral("Top ring"), 300, 8,
                                                              testbuild::at({10, -20, 600}, tilted),
                                                              QColor("#b5893c"))));
    hoops_.push_back(testbuild::addHoop(doc_, testbuild::ring(QStringLiteral("Mittelring äöü"), 200,
                                                              6, testbuild::at({0, 50, 400}),
                                                              QColor(40, 200, 90, 128))));
    hoops_.push_back(
        testbuild::addHoop(doc_, testbuild::ring(QString(), 250, 10, testbuild::at({-30, 0, 200}),
                                                 QColor("#3333cc"))));
    const auto a = testbuild::addSector(doc_, hoops_[0], 12);
    const auto b = testbuild::addSector(doc_, hoops_[1], 12);
    testbuild::addStringing(doc_, a, b, QStringLiteral("shifted"), {{QStringLiteral("k"), 3}});
    testbuild::addHook(doc_, testbuild::hook(hoops_[0], {0, 0, 900}, {150, 0, 0}, 300));
}

void TestThreeMf::formatTable() {
    QCOMPARE(interchange::formatFromName(QStringLiteral("3MF")),
             std::optional(interchange::ExportFormat::ThreeMf));
    QCOMPARE(interchange::formatFromPath(QStringLiteral("/a/b.3mf")),
             std::optional(interchange::ExportFormat::ThreeMf));
    const interchange::ExportFormatInfo& info =
        interchange::formatInfo(interchange::ExportFormat::ThreeMf);
    QCOMPARE(QString::fromLatin1(info.extension), QStringLiteral("3mf"));
    QVERIFY(info.holdsColours);
    QVERIFY(!info.holdsLines);
    QVERIFY(!info.yUp);
    QVERIFY(!info.upChoosable);
    QCOMPARE(info.defaultScale, 1.0);
    QVERIFY(interchange::formatNameList().contains(QStringLiteral("3mf")));
}

void TestThreeMf::oneObjectPerHoop() {
    const QString path = tmp_.filePath(QStringLiteral("hoops.3mf"));
    interchange::ExportOptions options;
    options.strings = interchange::StringsAs::None;
    QString error;
    QVERIFY2(interchange::exportDocument(doc_, options, path, &error), qPrintable(error));
    const ThreeMf file = readThreeMf(path);
    QVERIFY2(file.read, qPrintable(file.error));
    QCOMPARE(file.unit, DWORD(NMR::MODELUNIT_MILLIMETER));
    QCOMPARE(file.objects.size(), hoops_.size());
    QCOMPARE(file.buildItems, int(hoops_.size()));
    QCOMPARE(file.buildItemsWithTransform, 0); // the poses are in the vertices

    for (std::size_t i = 0; i < hoops_.size(); ++i) {
        const model::Hoop& hoop = *doc_.hoop(hoops_[i]);
        const Object& o = file.objects[i];
        // Its name (free text in 3MF; a hoop without one gets the part's name), its colour.
        if (hoop.name.isEmpty())
            QCOMPARE(o.name, QStringLiteral("hoop_%1").arg(hoop.id.value));
        else
            QCOMPARE(o.name, hoop.name);
        QVERIFY(o.partNumber.startsWith(QStringLiteral("hoop_%1").arg(hoop.id.value)));
        QVERIFY(o.hasColour);
        QCOMPARE(o.colour.rgba(), hoop.colour.rgba());

        // The hoop's surface: its welded vertices, every triangle, closed and outward.
        const sweep::TriangleMesh& mesh = doc_.solid(hoop.id).mesh();
        const interchange::MeshTopology topology = interchange::checkTopology(mesh);
        QCOMPARE(o.vertices.size(), topology.weldedVertexCount);
        QCOMPARE(o.triangles.size(), mesh.triangleCount() - topology.degenerateTriangles);
        QVERIFY(closedAndOriented(o));
        QVERIFY(o.manifold);
        const double expected = doc_.solid(hoop.id).massProperties(1.0).volume;
        QVERIFY2(std::abs(volume(o) - expected) < 0.005 * expected,
                 qPrintable(QStringLiteral("%1 vs %2 mm3").arg(volume(o)).arg(expected)));
        // World millimetres: the pose applied.
        QVERIFY(near(bounds(o), worldBounds(doc_, hoop.id), 1e-3));
    }
}

void TestThreeMf::stringsAsTubes() {
    const QString path = tmp_.filePath(QStringLiteral("tubes.3mf"));
    QString error;
    QVERIFY2(interchange::exportDocument(doc_, {}, path, &error), qPrintable(error));
    const ThreeMf file = readThreeMf(path);
    QVERIFY2(file.read, qPrintable(file.error));
    // Hoops, then one object per stringing, then the hook strings.
    QCOMPARE(file.objects.size(), hoops_.size() + doc_.stringings().size() + 1);
    const model::Stringing& stringing = doc_.stringings().front();
    const Object& strings = file.objects[hoops_.size()];
    const auto count = doc_.strings(stringing.id).size();
    QVERIFY(count > 5);
    QVERIFY(strings.name.startsWith(QStringLiteral("stringing_")));
    QCOMPARE(strings.colour.rgba(), stringing.colour.rgba());
    // Each string a closed six-sided prism: 12 vertices once the caps share the rims' corners.
    QCOMPARE(strings.triangles.size(), count * interchange::tubeTriangleCount(6));
    QCOMPARE(strings.vertices.size(), count * 12);
    QVERIFY(closedAndOriented(strings));
    const double r = 0.5 * stringing.material.diameterMm;
    double expected = 0.0; // a hexagonal prism: (3 sqrt(3) / 2) r^2 per mm of length
    for (const model::StringSegment& s : doc_.strings(stringing.id))
        expected += 1.5 * std::sqrt(3.0) * r * r * (s.b - s.a).norm();
    QVERIFY2(std::abs(volume(strings) - expected) < 0.005 * expected,
             qPrintable(QStringLiteral("%1 vs %2").arg(volume(strings)).arg(expected)));
    const Object& hooks = file.objects.back();
    QCOMPARE(hooks.name, QStringLiteral("hook_strings"));
    QCOMPARE(hooks.triangles.size(), interchange::tubeTriangleCount(6));
    QVERIFY(closedAndOriented(hooks));
}

void TestThreeMf::unitFollowsScale() {
    struct Case {
        double scale;
        DWORD unit;
        double factor; // file coordinates per mm
    };
    const Case cases[] = {{0.001, NMR::MODELUNIT_METER, 0.001},
                          {0.1, NMR::MODELUNIT_CENTIMETER, 0.1},
                          {1.0 / 25.4, NMR::MODELUNIT_INCH, 1.0 / 25.4},
                          {2.0, NMR::MODELUNIT_MILLIMETER, 2.0}}; // a resize, in mm
    for (const Case& c : cases) {
        const QString path = tmp_.filePath(QStringLiteral("scale-%1.3mf").arg(c.scale));
        interchange::ExportOptions options;
        options.strings = interchange::StringsAs::None;
        options.scale = c.scale;
        QString error;
        QVERIFY2(interchange::exportDocument(doc_, options, path, &error), qPrintable(error));
        const ThreeMf file = readThreeMf(path);
        QVERIFY2(file.read, qPrintable(file.error));
        QCOMPARE(file.unit, c.unit);
        const Eigen::AlignedBox3d mm = worldBounds(doc_, hoops_[0]);
        const Eigen::AlignedBox3d expected(mm.min() * c.factor, mm.max() * c.factor);
        QVERIFY2(near(bounds(file.objects[0]), expected, 1e-3 * std::max(1.0, c.factor)),
                 qPrintable(QString::number(c.scale)));
    }
}

void TestThreeMf::meshPartsAndOpenHoops() {
    // Every example's hoops — swept, freehand, open with caps, imported mesh parts — are closed
    // objects of the solid's volume.
    for (const char* name : {"mesh_part.sculpt", "freehand.sculpt", "gabo_s.sculpt"}) {
        model::Document doc;
        QString error;
        QVERIFY2(doc.load(example(QString::fromLatin1(name)), &error), qPrintable(error));
        const QString path = tmp_.filePath(QString::fromLatin1(name) + QStringLiteral(".3mf"));
        interchange::ExportOptions options;
        options.strings = interchange::StringsAs::None;
        QVERIFY2(interchange::exportDocument(doc, options, path, &error), qPrintable(error));
        const ThreeMf file = readThreeMf(path);
        QVERIFY2(file.read, qPrintable(file.error));
        QCOMPARE(file.objects.size(), doc.hoops().size());
        for (std::size_t i = 0; i < doc.hoops().size(); ++i) {
            const Object& o = file.objects[i];
            QVERIFY2(closedAndOriented(o), qPrintable(QStringLiteral("%1 %2").arg(name).arg(i)));
            const double expected = doc.solid(doc.hoops()[i].id).massProperties(1.0).volume;
            QVERIFY2(
                std::abs(volume(o) - expected) < 0.005 * expected,
                qPrintable(QStringLiteral("%1: %2 vs %3").arg(name).arg(volume(o)).arg(expected)));
        }
    }
}

void TestThreeMf::cancelLeavesNoFile() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("cancel.3mf"));
    QVERIFY(writeFile(path, "old contents"));
    interchange::ExportOptions options;
    std::vector<double> fractions;
    options.progress = [&](double f) {
        fractions.push_back(f);
        return fractions.size() < 3; // cancel on the third call, inside the hoops
    };
    QString error;
    QVERIFY(!interchange::exportDocument(doc_, options, path, &error));
    QCOMPARE(error, QStringLiteral("cancelled"));
    QCOMPARE(readFile(path), QByteArray("old contents"));
    QCOMPARE(entries(dir.path()), QStringList{QStringLiteral("cancel.3mf")});

    // Uncancelled: called per part, rising from 0 to 1, and only the target is left.
    fractions.clear();
    options.progress = [&](double f) {
        fractions.push_back(f);
        return true;
    };
    QVERIFY2(interchange::exportDocument(doc_, options, path, &error), qPrintable(error));
    QVERIFY(fractions.size() >= hoops_.size() + 2);
    QCOMPARE(fractions.front(), 0.0);
    QCOMPARE(fractions.back(), 1.0);
    QVERIFY(std::is_sorted(fractions.begin(), fractions.end()));
    QVERIFY(readThreeMf(path).read);
    QCOMPARE(entries(dir.path()), QStringList{QStringLiteral("cancel.3mf")});
}

void TestThreeMf::badOptionsRefused() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("bad.3mf"));
    QString error;
    interchange::ExportOptions options;
    options.strings = interchange::StringsAs::Lines;
    QVERIFY(!interchange::exportDocument(doc_, options, path, &error));
    QVERIFY2(error.contains(QStringLiteral("cannot hold lines")), qPrintable(error));
    QVERIFY(isOneLine(error));
    options = {};
    options.up = interchange::UpAxis::Y;
    QVERIFY(!interchange::exportDocument(doc_, options, path, &error));
    QVERIFY2(error.contains(QStringLiteral("z-up")), qPrintable(error));
    model::Document empty;
    QVERIFY(!interchange::exportDocument(empty, {}, path, &error));
    QVERIFY2(error.contains(QStringLiteral("nothing to export")), qPrintable(error));
    QVERIFY(
        !interchange::exportDocument(doc_, {}, dir.filePath(QStringLiteral("no/x.3mf")), &error));
    QVERIFY2(error.contains(QStringLiteral("does not exist")), qPrintable(error));
    QVERIFY(QDir(dir.path()).mkpath(QStringLiteral("adir.3mf")));
    QVERIFY(
        !interchange::exportDocument(doc_, {}, dir.filePath(QStringLiteral("adir.3mf")), &error));
    QVERIFY2(error.contains(QStringLiteral("folder")), qPrintable(error));
    QCOMPARE(entries(dir.path()), QStringList{QStringLiteral("adir.3mf")});
}

void TestThreeMf::cli() {
    const QString sculpt = example(QStringLiteral("hyperboloid.sculpt"));
    const QString out = tmp_.filePath(QStringLiteral("cli.3mf"));
    const clitest::Result r = clitest::runCli(
        {QStringLiteral("export"), sculpt, QStringLiteral("--out"), out, QStringLiteral("--format"),
         QStringLiteral("3mf"), QStringLiteral("--strings"), QStringLiteral("none")});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    model::Document doc;
    QVERIFY(doc.load(sculpt));
    const ThreeMf file = readThreeMf(out);
    QVERIFY2(file.read, qPrintable(file.error));
    QCOMPARE(file.unit, DWORD(NMR::MODELUNIT_MILLIMETER));
    QCOMPARE(file.objects.size(), doc.hoops().size());
    for (std::size_t i = 0; i < doc.hoops().size(); ++i)
        QCOMPARE(file.objects[i].colour.rgb(), doc.hoops()[i].colour.rgb());
    // Lines cannot go into a 3MF: usage error, one line.
    const clitest::Result lines =
        clitest::runCli({QStringLiteral("export"), sculpt, QStringLiteral("--out"),
                         tmp_.filePath(QStringLiteral("cli-lines.3mf")),
                         QStringLiteral("--strings"), QStringLiteral("lines")});
    QCOMPARE(lines.exitCode, 2);
    QVERIFY2(isOneLine(lines.err) && lines.err.contains(QStringLiteral("lines")),
             qPrintable(lines.err));
    QVERIFY(!QFileInfo::exists(tmp_.filePath(QStringLiteral("cli-lines.3mf"))));
}

QTEST_GUILESS_MAIN(TestThreeMf)
#include "tst_threemf.moc"
