// ThreeMfWriter: the document's parts (ExportMeshes.h) as 3MF mesh objects through lib3mf's C
// interface (NMR_DLLInterfaces.h), written into a temporary folder beside the target and renamed
// into place (see ThreeMfWriter.h).
#include "ThreeMfWriter.h"

#include "ExportTarget.h"

#include <Model/COM/NMR_DLLInterfaces.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <unordered_map>
#include <vector>

namespace interchange {

namespace {

/// One lib3mf instance, released when it goes out of scope.
class Handle {
public:
    Handle() = default;
    ~Handle() {
        if (p_)
            NMR::lib3mf_release(p_);
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    NMR::PLib3MFBase* get() const { return p_; }
    NMR::PLib3MFBase** out() { return &p_; }

private:
    NMR::PLib3MFBase* p_ = nullptr;
};

struct Failure {
    QString message;
};

/// Throws Failure with lib3mf's own message for `instance` when `result` is not success.
void check(LIB3MFRESULT result, NMR::PLib3MFBase* instance, const char* what) {
    if (result == LIB3MF_OK)
        return;
    QString why;
    if (instance) {
        DWORD code = 0;
        LPCSTR message = nullptr;
        if (NMR::lib3mf_getlasterror(instance, &code, &message) == LIB3MF_OK && message)
            why = QString::fromUtf8(message);
    }
    if (why.isEmpty())
        why = QStringLiteral("error 0x%1").arg(static_cast<qulonglong>(result), 0, 16);
    throw Failure{QStringLiteral("lib3mf could not %1: %2").arg(QLatin1String(what), why)};
}

struct Unit {
    double scale;
    const char* name;
    NMR::eModelUnit unit;
};

constexpr std::array<Unit, 6> kUnits = {{
    {1.0, "millimeter", NMR::MODELUNIT_MILLIMETER},
    {0.1, "centimeter", NMR::MODELUNIT_CENTIMETER},
    {0.001, "meter", NMR::MODELUNIT_METER},
    {1.0 / 25.4, "inch", NMR::MODELUNIT_INCH},
    {1.0 / 304.8, "foot", NMR::MODELUNIT_FOOT},
    {1000.0, "micron", NMR::MODELUNIT_MICROMETER},
}};

const Unit& unitFor(double scale) {
    for (const Unit& u : kUnits)
        if (std::abs(scale - u.scale) <= 1e-9 * u.scale)
            return u;
    return kUnits.front();
}

/// A part's mesh with coincident vertices joined (bit-equal float positions: the sweep repeats
/// its seam vertices, a tube its cap rims, with the same coordinates) and the triangles that
/// collapse to an edge dropped: 3MF keeps positions only, and each object must be closed.
void joinedGeometry(const sweep::TriangleMesh& mesh, std::vector<NMR::MODELMESHVERTEX>& vertices,
                    std::vector<NMR::MODELMESHTRIANGLE>& triangles) {
    struct Key {
        std::array<float, 3> p;
        bool operator==(const Key& o) const { return std::memcmp(p.data(), o.p.data(), 12) == 0; }
    };
    struct KeyHash {
        std::size_t operator()(const Key& k) const {
            std::uint32_t b[3];
            std::memcpy(b, k.p.data(), 12);
            return (std::size_t(b[0]) * 73856093u) ^ (std::size_t(b[1]) * 19349663u) ^
                   (std::size_t(b[2]) * 83492791u);
        }
    };
    std::unordered_map<Key, DWORD, KeyHash> index;
    index.reserve(mesh.vertexCount());
    std::vector<DWORD> remap(mesh.vertexCount());
    vertices.clear();
    vertices.reserve(mesh.vertexCount());
    for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
        Key key{{mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2]}};
        for (float& c : key.p)
            if (c == 0.0f)
                c = 0.0f; // -0 and +0 are one point
        auto [it, inserted] = index.emplace(key, static_cast<DWORD>(vertices.size()));
        if (inserted) {
            NMR::MODELMESHVERTEX vertex;
            std::copy(key.p.begin(), key.p.end(), vertex.m_fPosition);
            vertices.push_back(vertex);
        }
        remap[v] = it->second;
    }
    triangles.clear();
    triangles.reserve(mesh.triangleCount());
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        NMR::MODELMESHTRIANGLE tri;
        for (int c = 0; c < 3; ++c)
            tri.m_nIndices[c] = remap[mesh.indices[3 * t + c]];
        if (tri.m_nIndices[0] == tri.m_nIndices[1] || tri.m_nIndices[1] == tri.m_nIndices[2] ||
            tri.m_nIndices[0] == tri.m_nIndices[2])
            continue;
        triangles.push_back(tri);
    }
}

BYTE channel(double c) {
    return static_cast<BYTE>(std::clamp(std::lround(c * 255.0), 0l, 255l));
}

/// The object's display name: the hoop's own name where it has one (3MF names are free text),
/// else the part's file-safe name.
QString objectName(const model::Document& document, const ExportPart& part, std::size_t index) {
    if (part.kind == ExportPart::Kind::Hoop && index < document.hoops().size() &&
        !document.hoops()[index].name.trimmed().isEmpty())
        return document.hoops()[index].name.trimmed();
    return part.name;
}

QString oneLine(QString text) {
    text.replace(QLatin1Char('\n'), QLatin1Char(' '));
    return text.simplified();
}

} // namespace

const char* threeMfUnitName(double scale) {
    return unitFor(scale > 0.0 ? scale : 1.0).name;
}

bool writeThreeMf(const model::Document& document, const ExportOptions& options,
                  const QString& path, QString* error) {
    auto fail = [&](const QString& message) {
        if (error)
            *error = oneLine(message);
        return false;
    };
    if (options.strings == StringsAs::Lines)
        return fail(QStringLiteral("3MF files cannot hold lines: export strings as tubes or none"));
    const QFileInfo target(path);
    const QDir folder = target.absoluteDir();
    if (const QString problem = detail::targetProblem(path); !problem.isEmpty())
        return fail(problem);
    auto cancelled = [&](double fraction) {
        return options.progress && !options.progress(fraction);
    };

    try {
        const double scale = options.scale > 0.0 ? options.scale : 1.0;
        PartOptions partOptions;
        partOptions.strings = options.strings;
        partOptions.tubes = options.tubes;
        partOptions.scale = scale; // 3MF is z-up, like the document: no change of axes
        const std::vector<ExportPart> parts = buildExportParts(document, partOptions);
        if (parts.empty())
            return fail(QStringLiteral("nothing to export: the sculpture has no hoops%1")
                            .arg(options.strings == StringsAs::None
                                     ? QString()
                                     : QStringLiteral(", strings or hooks")));
        if (cancelled(0.0))
            return fail(QStringLiteral("cancelled"));

        Handle model;
        check(NMR::lib3mf_createmodel(model.out()), nullptr, "start a model");
        check(NMR::lib3mf_model_setunit(model.get(), unitFor(scale).unit), model.get(),
              "set the unit");
        check(NMR::lib3mf_model_addmetadatautf8(model.get(), "Application", "StringSculpt"),
              model.get(), "add metadata");

        // One base material per part, in one group: its name and display colour (sRGB + alpha).
        Handle materials;
        check(NMR::lib3mf_model_addbasematerialgroup(model.get(), materials.out()), model.get(),
              "add the materials");
        DWORD materialGroup = 0;
        check(NMR::lib3mf_basematerial_getresourceid(materials.get(), &materialGroup),
              materials.get(), "add the materials");

        std::vector<NMR::MODELMESHVERTEX> vertices;
        std::vector<NMR::MODELMESHTRIANGLE> triangles;
        for (std::size_t i = 0; i < parts.size(); ++i) {
            const ExportPart& part = parts[i];
            if (cancelled(0.9 * double(i) / double(parts.size())))
                return fail(QStringLiteral("cancelled"));
            joinedGeometry(part.mesh, vertices, triangles);
            if (triangles.empty())
                continue;
            const QByteArray name = objectName(document, part, i).toUtf8();
            DWORD material = 0;
            check(NMR::lib3mf_basematerial_addmaterialutf8(
                      materials.get(),
                      (part.name + QStringLiteral("_material")).toUtf8().constData(),
                      channel(part.colour.redF()), channel(part.colour.greenF()),
                      channel(part.colour.blueF()), &material),
                  materials.get(), "add a material");
            // addmaterial leaves alpha 0 (#RRGGBB00, fully transparent): set it explicitly.
            check(NMR::lib3mf_basematerial_setdisplaycolorrgba(
                      materials.get(), material, channel(part.colour.redF()),
                      channel(part.colour.greenF()), channel(part.colour.blueF()),
                      channel(part.colour.alphaF())),
                  materials.get(), "set a colour");

            Handle mesh;
            check(NMR::lib3mf_model_addmeshobject(model.get(), mesh.out()), model.get(),
                  "add a mesh object");
            check(NMR::lib3mf_object_setnameutf8(mesh.get(), name.constData()), mesh.get(),
                  "name an object");
            check(NMR::lib3mf_object_setpartnumberutf8(mesh.get(), part.name.toUtf8().constData()),
                  mesh.get(), "name an object");
            check(NMR::lib3mf_meshobject_setgeometry(
                      mesh.get(), vertices.data(), static_cast<DWORD>(vertices.size()),
                      triangles.data(), static_cast<DWORD>(triangles.size())),
                  mesh.get(), "store a mesh");
            Handle property;
            check(NMR::lib3mf_object_createdefaultpropertyhandler(mesh.get(), property.out()),
                  mesh.get(), "colour an object");
            check(NMR::lib3mf_defaultpropertyhandler_setbasematerial(property.get(), materialGroup,
                                                                     material),
                  property.get(), "colour an object");
            Handle item; // the vertices are in world coordinates already: no transform
            check(NMR::lib3mf_model_addbuilditem(model.get(), mesh.get(), nullptr, item.out()),
                  model.get(), "add a build item");
        }

        QTemporaryDir staging(folder.filePath(QStringLiteral(".stringsculpt-export-XXXXXX")));
        if (!staging.isValid())
            return fail(QStringLiteral("cannot write to folder '%1': %2")
                            .arg(folder.path(), staging.errorString()));
        const QString stagedPath = staging.filePath(QStringLiteral("export.3mf"));
        Handle writer;
        check(NMR::lib3mf_model_querywriter(model.get(), "3mf", writer.out()), model.get(),
              "start the writer");
        check(NMR::lib3mf_writer_writetofileutf8(writer.get(),
                                                 QFile::encodeName(stagedPath).constData()),
              writer.get(), "write the file");
        if (QFileInfo(stagedPath).size() <= 0)
            return fail(QStringLiteral("cannot export '%1': lib3mf wrote no file").arg(path));
        if (cancelled(1.0))
            return fail(QStringLiteral("cancelled"));
        if (const QString problem = detail::moveIntoPlace(stagedPath, target.absoluteFilePath());
            !problem.isEmpty())
            return fail(problem);
    } catch (const Failure& failure) {
        return fail(QStringLiteral("cannot export '%1': %2").arg(path, failure.message));
    } catch (const std::exception& e) {
        return fail(
            QStringLiteral("cannot export '%1': %2").arg(path, QString::fromLocal8Bit(e.what())));
    }
    return true;
}

} // namespace interchange
