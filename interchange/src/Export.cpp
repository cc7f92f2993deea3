// Export: the document's parts (ExportMeshes.h) as an aiScene, written by Assimp's exporter (glb by
// GlbWriter.cpp through tinygltf) into a temporary folder beside the target, then renamed into
// place (see Export.h).
#include "interchange/Export.h"

#include "ExportTarget.h"

#include "GlbWriter.h"
#include "StepWriter.h"
#include "ThreeMfWriter.h"

#include <assimp/Exporter.hpp>
#include <assimp/material.h>
#include <assimp/scene.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <system_error>

namespace interchange {

namespace {

const char* assimpFormatId(ExportFormat format) {
    switch (format) {
    case ExportFormat::Obj:
        return "obj";
    case ExportFormat::Stl:
        return "stlb";
    case ExportFormat::Ply:
        return "plyb";
    case ExportFormat::PlyAscii:
        return "ply";
    case ExportFormat::Glb: // written by GlbWriter (tinygltf), not Assimp
        break;
    case ExportFormat::ThreeDs:
        return "3ds";
    case ExportFormat::X3d:
        return "x3d";
    case ExportFormat::Step: // written by StepWriter, not Assimp
        break;
    case ExportFormat::ThreeMf: // written by ThreeMfWriter (lib3mf), not Assimp
        break;
    }
    return "obj";
}

/// 3DS indexes vertices and faces with 16 bits.
std::size_t vertexLimit(ExportFormat format) {
    return format == ExportFormat::ThreeDs ? 65535 : 0;
}

/// One part split into pieces of at most `limit` vertices and triangles (whole triangles, indices
/// remapped); limit 0 = no split.
std::vector<ExportPart> splitPart(ExportPart part, std::size_t limit) {
    if (limit == 0 || (part.mesh.vertexCount() <= limit && part.mesh.triangleCount() <= limit))
        return {std::move(part)};
    std::vector<ExportPart> pieces;
    const sweep::TriangleMesh& m = part.mesh;
    ExportPart piece;
    std::map<std::uint32_t, std::uint32_t> remap;
    auto flush = [&] {
        if (piece.mesh.indices.empty())
            return;
        piece.kind = part.kind;
        piece.colour = part.colour;
        piece.name = part.name + QStringLiteral("_%1").arg(pieces.size() + 1);
        piece.mesh.uv.assign(piece.mesh.vertexCount() * 2, 0.0f);
        pieces.push_back(std::move(piece));
        piece = ExportPart();
        remap.clear();
    };
    for (std::size_t t = 0; t < m.triangleCount(); ++t) {
        if (piece.mesh.vertexCount() + 3 > limit || piece.mesh.triangleCount() + 1 > limit)
            flush();
        for (int c = 0; c < 3; ++c) {
            const std::uint32_t old = m.indices[3 * t + c];
            auto [it, inserted] =
                remap.emplace(old, static_cast<std::uint32_t>(piece.mesh.vertexCount()));
            if (inserted) {
                for (int k = 0; k < 3; ++k) {
                    piece.mesh.positions.push_back(m.positions[3 * old + k]);
                    piece.mesh.normals.push_back(
                        m.normals.size() > 3 * old + k ? m.normals[3 * old + k] : 0.0f);
                }
            }
            piece.mesh.indices.push_back(it->second);
        }
    }
    flush();
    return pieces;
}

aiMesh* toAiMesh(const ExportPart& part, unsigned materialIndex, bool vertexColours) {
    auto mesh = std::make_unique<aiMesh>();
    mesh->mName = aiString(part.name.toStdString());
    mesh->mMaterialIndex = materialIndex;
    const std::size_t n = part.mesh.vertexCount();
    mesh->mNumVertices = static_cast<unsigned>(n);
    mesh->mVertices = new aiVector3D[n];
    const bool lines = !part.lines.empty();
    if (!lines)
        mesh->mNormals = new aiVector3D[n];
    for (std::size_t v = 0; v < n; ++v) {
        mesh->mVertices[v] = aiVector3D(part.mesh.positions[3 * v], part.mesh.positions[3 * v + 1],
                                        part.mesh.positions[3 * v + 2]);
        if (!lines) {
            if (part.mesh.normals.size() >= 3 * v + 3)
                mesh->mNormals[v] =
                    aiVector3D(part.mesh.normals[3 * v], part.mesh.normals[3 * v + 1],
                               part.mesh.normals[3 * v + 2]);
            else
                mesh->mNormals[v] = aiVector3D(0, 0, 1);
        }
    }
    if (vertexColours) {
        mesh->mColors[0] = new aiColor4D[n];
        const aiColor4D c(part.colour.redF(), part.colour.greenF(), part.colour.blueF(), 1.0f);
        for (std::size_t v = 0; v < n; ++v)
            mesh->mColors[0][v] = c;
    }
    const unsigned corners = lines ? 2 : 3;
    const std::vector<std::uint32_t>& indices = lines ? part.lines : part.mesh.indices;
    const std::size_t faces = indices.size() / corners;
    mesh->mPrimitiveTypes = lines ? aiPrimitiveType_LINE : aiPrimitiveType_TRIANGLE;
    mesh->mNumFaces = static_cast<unsigned>(faces);
    mesh->mFaces = new aiFace[faces];
    for (std::size_t f = 0; f < faces; ++f) {
        aiFace& face = mesh->mFaces[f];
        face.mNumIndices = corners;
        face.mIndices = new unsigned[corners];
        for (unsigned c = 0; c < corners; ++c)
            face.mIndices[c] = indices[corners * f + c];
    }
    return mesh.release();
}

aiMaterial* toAiMaterial(const QString& name, const QColor& colour) {
    auto* material = new aiMaterial();
    const aiString aiName(name.toStdString());
    material->AddProperty(&aiName, AI_MATKEY_NAME);
    const aiColor3D diffuse(colour.redF(), colour.greenF(), colour.blueF());
    material->AddProperty(&diffuse, 1, AI_MATKEY_COLOR_DIFFUSE);
    const aiColor3D ambient(0.1f * diffuse.r, 0.1f * diffuse.g, 0.1f * diffuse.b);
    material->AddProperty(&ambient, 1, AI_MATKEY_COLOR_AMBIENT);
    const aiColor4D base(colour.redF(), colour.greenF(), colour.blueF(), 1.0f);
    material->AddProperty(&base, 1, AI_MATKEY_BASE_COLOR);
    const float opacity = static_cast<float>(colour.alphaF()); // MTL d, X3D transparency
    material->AddProperty(&opacity, 1, AI_MATKEY_OPACITY);
    return material;
}

/// One mesh, one material and one child node of the root per part (nodes carry identity
/// transforms: the parts are in world coordinates already).
std::unique_ptr<aiScene> buildScene(const std::vector<ExportPart>& parts, bool vertexColours) {
    auto scene = std::make_unique<aiScene>();
    scene->mRootNode = new aiNode("StringSculpt");
    const auto count = static_cast<unsigned>(parts.size());
    // Assimp exporters expect at least one material even for an empty scene.
    const unsigned materials = std::max(count, 1u);
    scene->mMaterials = new aiMaterial*[materials]();
    if (count == 0) {
        scene->mMaterials[0] = toAiMaterial(QStringLiteral("default"), Qt::lightGray);
        scene->mNumMaterials = 1;
    }
    if (count > 0) {
        scene->mMeshes = new aiMesh*[count]();
        scene->mRootNode->mChildren = new aiNode*[count]();
    }
    for (unsigned i = 0; i < count; ++i) {
        scene->mMaterials[i] =
            toAiMaterial(parts[i].name + QStringLiteral("_material"), parts[i].colour);
        scene->mNumMaterials = i + 1;
        scene->mMeshes[i] = toAiMesh(parts[i], i, vertexColours);
        scene->mNumMeshes = i + 1;
        auto* node = new aiNode(parts[i].name.toStdString());
        node->mParent = scene->mRootNode;
        node->mNumMeshes = 1;
        node->mMeshes = new unsigned[1]{i};
        scene->mRootNode->mChildren[i] = node;
        scene->mRootNode->mNumChildren = i + 1;
    }
    return scene;
}

QString oneLine(QString text) {
    text.replace(QLatin1Char('\n'), QLatin1Char(' '));
    return text.simplified();
}

struct FixFailure {
    QString message;
};

QByteArray readAll(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        throw FixFailure{QStringLiteral("cannot read back '%1': %2")
                             .arg(QFileInfo(path).fileName(), file.errorString())};
    return file.readAll();
}

void writeAll(const QString& path, const QByteArray& bytes) {
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate) || file.write(bytes) != bytes.size())
        throw FixFailure{QStringLiteral("cannot write '%1': %2")
                             .arg(QFileInfo(path).fileName(), file.errorString())};
}

/// OBJ: an `o` line before each part's `g` group, so that Blender and other tools that make one
/// object per `o` (and merge all groups into one object) keep the parts apart.
void fixObj(const QString& path) {
    const QByteArray bytes = readAll(path);
    QByteArray out;
    out.reserve(bytes.size() + 4096);
    qsizetype at = 0;
    while (at < bytes.size()) {
        qsizetype end = bytes.indexOf('\n', at);
        end = end < 0 ? bytes.size() : end + 1;
        const QByteArray line = bytes.mid(at, end - at);
        if (line.startsWith("g "))
            out.append("o ").append(line.mid(2).trimmed()).append('\n');
        out.append(line);
        at = end;
    }
    writeAll(path, out);
}

/// X3D: no empty <ImageTexture/> (readers warn about it on every shape); lengths in X3D are metres,
/// so a file written at another scale says so with a UNIT statement (X3D 3.3).
void fixX3d(const QString& path, double scale) {
    const QByteArray bytes = readAll(path);
    QByteArray out;
    out.reserve(bytes.size());
    qsizetype at = 0;
    bool unitWritten = std::abs(scale - 0.001) < 1e-12;
    while (at < bytes.size()) {
        qsizetype end = bytes.indexOf('\n', at);
        end = end < 0 ? bytes.size() : end + 1;
        const QByteArray line = bytes.mid(at, end - at);
        at = end;
        if (line.trimmed() == "<ImageTexture/>")
            continue;
        out.append(line);
        if (!unitWritten && line.trimmed() == "<head>") {
            const QString name = std::abs(scale - 1.0) < 1e-12   ? QStringLiteral("millimetre")
                                 : std::abs(scale - 0.1) < 1e-12 ? QStringLiteral("centimetre")
                                                                 : QStringLiteral("file unit");
            out.append(QStringLiteral("\t<unit category='length' name='%1' "
                                      "conversionFactor='%2'/>\n")
                           .arg(name)
                           .arg(0.001 / scale, 0, 'g', 12)
                           .toUtf8());
            unitWritten = true;
        }
    }
    writeAll(path, out);
}

} // namespace

double srgbToLinear(double c) {
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

bool exportsYUp(ExportFormat format, const ExportOptions& options) {
    const ExportFormatInfo& info = formatInfo(format);
    return info.upChoosable && options.up ? *options.up == UpAxis::Y : info.yUp;
}

std::optional<ExportFormat> resolveExport(const ExportOptions& options, const QString& path,
                                          QString* error) {
    auto fail = [&](const QString& message) -> std::optional<ExportFormat> {
        if (error)
            *error = message;
        return std::nullopt;
    };
    if (path.trimmed().isEmpty())
        return fail(QStringLiteral("no output file given"));
    std::optional<ExportFormat> format = options.format ? options.format : formatFromPath(path);
    if (!format)
        return fail(QStringLiteral("cannot tell the format from '%1': give one of %2")
                        .arg(QFileInfo(path).fileName(), formatNameList()));
    const ExportFormatInfo& info = formatInfo(*format);
    if (options.strings == StringsAs::Lines && !info.holdsLines)
        return fail(QStringLiteral("%1 files cannot hold lines: export strings as tubes or none")
                        .arg(QString::fromLatin1(info.name).toUpper()));
    if (!std::isfinite(options.scale) || options.scale < 0.0 ||
        (options.scale > 0.0 && options.scale < 1e-9) || options.scale > 1e9)
        return fail(QStringLiteral("scale must be a positive number, not %1").arg(options.scale));
    if (options.up && !info.upChoosable && (*options.up == UpAxis::Y) != info.yUp)
        return fail(QStringLiteral("%1 files are %2-up by their spec: the up axis can be chosen "
                                   "for OBJ, STL and PLY only")
                        .arg(QString::fromLatin1(info.name).toUpper(),
                             info.yUp ? QStringLiteral("y") : QStringLiteral("z")));
    if (options.holes && *format != ExportFormat::Step)
        return fail(QStringLiteral("holes can be drilled in STEP files only"));
    if (*format == ExportFormat::Step && options.scale > 0.0 &&
        std::abs(options.scale - 1.0) > 1e-12)
        return fail(QStringLiteral("STEP files are in millimetres (the file says so): no --scale"));
    if (!std::isfinite(options.holeDiameterMm) || options.holeDiameterMm < 0.0 ||
        options.holeDiameterMm > 1000.0)
        return fail(QStringLiteral("hole diameter must be a positive number of mm, not %1")
                        .arg(options.holeDiameterMm));
    if (options.tubes.sides < 3 || options.tubes.sides > 64)
        return fail(QStringLiteral("tubes need 3 to 64 sides, not %1").arg(options.tubes.sides));
    if (!(options.tubes.hookStringDiameterMm > 0.0) ||
        !std::isfinite(options.tubes.hookStringDiameterMm))
        return fail(QStringLiteral("hook string diameter must be positive"));
    return format;
}

bool exportDocument(const model::Document& document, const ExportOptions& options,
                    const QString& path, QString* error) {
    auto fail = [&](const QString& message) {
        if (error)
            *error = oneLine(message);
        return false;
    };
    const std::optional<ExportFormat> format = resolveExport(options, path, error);
    if (!format)
        return false;
    const ExportFormatInfo& info = formatInfo(*format);
    if (*format == ExportFormat::Step)
        return writeStep(document, options, path, error);
    if (*format == ExportFormat::ThreeMf)
        return writeThreeMf(document, options, path, error);

    const QFileInfo target(path);
    const QDir folder = target.absoluteDir();
    if (const QString problem = detail::targetProblem(path); !problem.isEmpty())
        return fail(problem);

    try {
        PartOptions partOptions;
        partOptions.strings = options.strings;
        partOptions.tubes = options.tubes;
        partOptions.scale = options.scale > 0.0 ? options.scale : info.defaultScale;
        if (exportsYUp(*format, options)) {
            // z-up (ours) -> y-up: x stays, y' = z, z' = -y.
            partOptions.axes << 1, 0, 0, 0, 0, 1, 0, -1, 0;
        }
        std::vector<ExportPart> parts;
        for (ExportPart& part : buildExportParts(document, partOptions))
            for (ExportPart& piece : splitPart(std::move(part), vertexLimit(*format)))
                parts.push_back(std::move(piece));
        if (parts.empty())
            return fail(QStringLiteral("nothing to export: the sculpture has no hoops%1")
                            .arg(options.strings == StringsAs::None
                                     ? QString()
                                     : QStringLiteral(", strings or hooks")));
        // Export into a fresh folder beside the target, so that side files (OBJ's MTL) get their
        // final names and nothing half-written ever has the target's name; then rename into place.
        QTemporaryDir staging(folder.filePath(QStringLiteral(".stringsculpt-export-XXXXXX")));
        if (!staging.isValid())
            return fail(QStringLiteral("cannot write to folder '%1': %2")
                            .arg(folder.path(), staging.errorString()));
        const QString stagedPath = staging.filePath(target.fileName());
        if (options.progress && !options.progress(0.0))
            return fail(QStringLiteral("cancelled"));
        if (*format == ExportFormat::Glb) {
            // One buffer through tinygltf: Assimp 5.2's glTF writer copies the whole buffer per
            // mesh (quadratic in the file's size; docs/INTERCHANGE.md).
            if (const QString problem = detail::writeGlb(parts, stagedPath); !problem.isEmpty())
                return fail(problem);
        } else {
            const std::unique_ptr<aiScene> scene =
                buildScene(parts, *format == ExportFormat::PlyAscii);
            Assimp::Exporter exporter;
            const aiReturn result = exporter.Export(scene.get(), assimpFormatId(*format),
                                                    QFile::encodeName(stagedPath).toStdString());
            if (result != aiReturn_SUCCESS) {
                const QString why = QString::fromUtf8(exporter.GetErrorString());
                return fail(QStringLiteral("cannot export '%1': %2")
                                .arg(path, why.isEmpty() ? QStringLiteral("Assimp failed") : why));
            }
        }
        if (options.progress && !options.progress(1.0))
            return fail(QStringLiteral("cancelled")); // the staging folder goes with its file
        if (!QFileInfo::exists(stagedPath))
            return fail(QStringLiteral("cannot export '%1': the exporter wrote no file").arg(path));
        try {
            if (*format == ExportFormat::Obj)
                fixObj(stagedPath);
            else if (*format == ExportFormat::X3d)
                fixX3d(stagedPath, partOptions.scale);
        } catch (const FixFailure& failure) {
            return fail(QStringLiteral("cannot export '%1': %2").arg(path, failure.message));
        }
        // The main file last: once it has its name, its side files are in place.
        QStringList files = QDir(staging.path()).entryList(QDir::Files | QDir::Hidden);
        files.removeAll(target.fileName());
        files.append(target.fileName());
        for (const QString& name : files)
            if (const QString problem =
                    detail::moveIntoPlace(staging.filePath(name), folder.filePath(name));
                !problem.isEmpty())
                return fail(problem);
    } catch (const std::exception& e) {
        return fail(
            QStringLiteral("cannot export '%1': %2").arg(path, QString::fromLocal8Bit(e.what())));
    }
    return true;
}

} // namespace interchange
