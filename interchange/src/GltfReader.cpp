// GltfReader: see GltfReader.h.
#include "GltfReader.h"

#include <tiny_gltf.h>

#include <Eigen/Geometry>

#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <limits>
#include <new>
#include <optional>
#include <string>

namespace interchange::detail {

namespace {

/// Room for `more` elements at the end, growing geometrically: a reserve of exactly the size
/// needed for every primitive instance would copy the whole output each time, which a scene of
/// many small instances (a node tree of 20,000 references to one triangle) turns quadratic.
template <typename T> void reserveGrowing(std::vector<T>& v, std::size_t more) {
    const std::size_t needed = v.size() + more;
    if (needed > v.capacity())
        v.reserve(std::max(needed, 2 * v.capacity()));
}

struct Failure {
    QString message;
};

/// What tinygltf may read from disk: files in the .gltf's folder or below, at most `maxBytes`
/// each; images are not read (they are never decoded here).
struct FileAccess {
    QString folder; // canonical; empty: nothing is read
    std::uint64_t maxBytes = 0;
    QString refused; // the first file refused, for the message
};

bool imageName(const QString& path) {
    static const QStringList images = {"png", "jpg", "jpeg", "ktx2", "webp", "gif", "bmp", "ktx"};
    return images.contains(QFileInfo(path).suffix().toLower());
}

QString inFolder(const FileAccess& access, const std::string& name) {
    if (access.folder.isEmpty())
        return {};
    const QString path =
        QFileInfo(QDir(access.folder), QString::fromStdString(name)).canonicalFilePath();
    if (path.isEmpty() || !path.startsWith(access.folder + QLatin1Char('/')))
        return {};
    return path;
}

bool fileExists(const std::string& name, void* user) {
    auto* access = static_cast<FileAccess*>(user);
    if (imageName(QString::fromStdString(name)))
        return false; // never read (a warning of tinygltf's, not a failure)
    const QString path = inFolder(*access, name);
    const bool exists = !path.isEmpty() && QFileInfo(path).isFile();
    if (!exists && access->refused.isEmpty())
        access->refused = QString::fromStdString(name);
    return exists;
}

std::string expandFilePath(const std::string& name, void*) {
    return name; // no shell expansion (tinygltf's default once ran wordexp on it)
}

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& name,
                   void* user) {
    auto* access = static_cast<FileAccess*>(user);
    const QString path = inFolder(*access, name);
    QFile file(path);
    const bool allowed = !path.isEmpty() && !imageName(path);
    if (!allowed || !file.open(QIODevice::ReadOnly) ||
        std::uint64_t(file.size()) > access->maxBytes) {
        if (access->refused.isEmpty() && !imageName(QString::fromStdString(name)))
            access->refused = QString::fromStdString(name);
        if (err)
            *err += "external file not read\n";
        return false;
    }
    const QByteArray bytes = file.readAll();
    out->assign(bytes.constData(), bytes.constData() + bytes.size());
    return true;
}

bool writeWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&,
                    void*) {
    if (err)
        *err += "writing is not allowed\n";
    return false;
}

bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int,
               const unsigned char*, int, void*) {
    return true; // images are not needed for a mesh: never decoded
}

QString firstLine(const std::string& text) {
    QString line = QString::fromStdString(text).section(QLatin1Char('\n'), 0, 0).simplified();
    if (line.size() > 160)
        line = line.left(157) + QStringLiteral("...");
    return line;
}

int componentCount(int type) {
    switch (type) {
    case TINYGLTF_TYPE_SCALAR:
        return 1;
    case TINYGLTF_TYPE_VEC2:
        return 2;
    case TINYGLTF_TYPE_VEC3:
        return 3;
    case TINYGLTF_TYPE_VEC4:
        return 4;
    default:
        return 0;
    }
}

int componentBytes(int componentType) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return 4;
    default:
        return 0;
    }
}

/// An accessor's elements, checked against its buffer view and buffer: `element(i)` points at the
/// bytes of element i (nullptr for an accessor without a buffer view: zeros by the spec).
struct AccessorView {
    const unsigned char* base = nullptr;
    std::size_t stride = 0;
    std::size_t count = 0;
    int componentType = 0;
    int components = 0;
    bool normalized = false;
    const unsigned char* element(std::size_t i) const { return base ? base + i * stride : nullptr; }
};

AccessorView viewOf(const tinygltf::Model& model, int index, const char* what) {
    if (index < 0 || std::size_t(index) >= model.accessors.size())
        throw Failure{QStringLiteral("%1 names accessor %2, the file has %3")
                          .arg(QLatin1String(what))
                          .arg(index)
                          .arg(model.accessors.size())};
    const tinygltf::Accessor& accessor = model.accessors[std::size_t(index)];
    if (accessor.sparse.isSparse)
        throw Failure{QStringLiteral("accessor %1 is sparse, which is not read here").arg(index)};
    AccessorView view;
    view.count = accessor.count;
    view.componentType = accessor.componentType;
    view.components = componentCount(accessor.type);
    view.normalized = accessor.normalized;
    const int bytes = componentBytes(accessor.componentType);
    if (view.components == 0 || bytes == 0)
        throw Failure{
            QStringLiteral("accessor %1 has an unknown type or component type").arg(index)};
    const std::uint64_t elementBytes = std::uint64_t(bytes) * std::uint64_t(view.components);
    if (accessor.bufferView < 0)
        return view; // all zeros
    if (std::size_t(accessor.bufferView) >= model.bufferViews.size())
        throw Failure{QStringLiteral("accessor %1 names buffer view %2, the file has %3")
                          .arg(index)
                          .arg(accessor.bufferView)
                          .arg(model.bufferViews.size())};
    const tinygltf::BufferView& bv = model.bufferViews[std::size_t(accessor.bufferView)];
    if (bv.buffer < 0 || std::size_t(bv.buffer) >= model.buffers.size())
        throw Failure{QStringLiteral("buffer view %1 names buffer %2, the file has %3")
                          .arg(accessor.bufferView)
                          .arg(bv.buffer)
                          .arg(model.buffers.size())};
    const std::vector<unsigned char>& data = model.buffers[std::size_t(bv.buffer)].data;
    const std::uint64_t viewEnd = std::uint64_t(bv.byteOffset) + std::uint64_t(bv.byteLength);
    if (bv.byteOffset > data.size() || bv.byteLength > data.size() || viewEnd > data.size())
        throw Failure{QStringLiteral("buffer view %1 reaches byte %2 of buffer %3, which has %4")
                          .arg(accessor.bufferView)
                          .arg(viewEnd)
                          .arg(bv.buffer)
                          .arg(data.size())};
    const std::uint64_t stride = bv.byteStride > 0 ? std::uint64_t(bv.byteStride) : elementBytes;
    if (stride < elementBytes)
        throw Failure{QStringLiteral("buffer view %1's stride (%2 bytes) is shorter than accessor "
                                     "%3's elements (%4 bytes)")
                          .arg(accessor.bufferView)
                          .arg(stride)
                          .arg(index)
                          .arg(elementBytes)};
    if (view.count > 0) {
        // The last element's end, in 64 bits: count and stride are the file's.
        const std::uint64_t count = view.count;
        if (count > std::numeric_limits<std::uint64_t>::max() / stride)
            throw Failure{QStringLiteral("accessor %1 claims %2 elements").arg(index).arg(count)};
        const std::uint64_t end =
            std::uint64_t(accessor.byteOffset) + (count - 1) * stride + elementBytes;
        if (accessor.byteOffset > bv.byteLength || end > bv.byteLength)
            throw Failure{QStringLiteral("accessor %1's %2 elements need %3 bytes, buffer view %4 "
                                         "has %5")
                              .arg(index)
                              .arg(count)
                              .arg(end)
                              .arg(accessor.bufferView)
                              .arg(bv.byteLength)};
    }
    view.base = data.data() + bv.byteOffset + accessor.byteOffset;
    view.stride = std::size_t(stride);
    return view;
}

/// Component c of element i as a double (normalized integers scaled as the spec says).
double component(const AccessorView& view, std::size_t i, int c) {
    const unsigned char* p = view.element(i);
    if (!p)
        return 0.0;
    p += std::size_t(c) * std::size_t(componentBytes(view.componentType));
    switch (view.componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float f;
        std::memcpy(&f, p, 4);
        return f;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return view.normalized ? *p / 255.0 : *p;
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
        const auto v = static_cast<std::int8_t>(*p);
        return view.normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t v;
        std::memcpy(&v, p, 2);
        return view.normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
        std::int16_t v;
        std::memcpy(&v, p, 2);
        return view.normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        std::uint32_t v;
        std::memcpy(&v, p, 4);
        return v;
    }
    default:
        return 0.0;
    }
}

/// A node's local transform: its matrix, or translation · rotation · scale.
Eigen::Matrix4d localTransform(const tinygltf::Node& node, int index) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    if (node.matrix.size() == 16) {
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                m(r, c) = node.matrix[std::size_t(4 * c + r)]; // column-major
    } else {
        Eigen::Affine3d t = Eigen::Affine3d::Identity();
        if (node.translation.size() == 3)
            t.translate(
                Eigen::Vector3d(node.translation[0], node.translation[1], node.translation[2]));
        if (node.rotation.size() == 4) {
            Eigen::Quaterniond q(node.rotation[3], node.rotation[0], node.rotation[1],
                                 node.rotation[2]); // glTF: x, y, z, w
            if (q.norm() > 0.0 && std::isfinite(q.norm()))
                t.rotate(q.normalized());
        }
        if (node.scale.size() == 3)
            t.scale(Eigen::Vector3d(node.scale[0], node.scale[1], node.scale[2]));
        m = t.matrix();
    }
    if (!m.allFinite())
        throw Failure{QStringLiteral("node %1's transform is not finite").arg(index)};
    return m;
}

class Reader {
public:
    Reader(const tinygltf::Model& model, std::uint64_t maxTriangles)
        : model_(model), maxTriangles_(maxTriangles) {}

    GltfMesh read() {
        if (!model_.scenes.empty()) {
            const int scene = model_.defaultScene >= 0 ? model_.defaultScene : 0;
            if (std::size_t(scene) >= model_.scenes.size())
                throw Failure{QStringLiteral("the default scene is %1, the file has %2")
                                  .arg(scene)
                                  .arg(model_.scenes.size())};
            onPath_.assign(model_.nodes.size(), 0);
            for (int node : model_.scenes[std::size_t(scene)].nodes)
                visit(node, Eigen::Matrix4d::Identity(), 0);
        } else { // no scene: every mesh once, untransformed
            for (std::size_t m = 0; m < model_.meshes.size(); ++m)
                addMesh(int(m), Eigen::Matrix4d::Identity());
        }
        if (out_.indices.empty())
            throw Failure{model_.meshes.empty()
                              ? QStringLiteral("the file holds no meshes")
                              : QStringLiteral("the file's scene holds no triangles")};
        if (!anyNormals_)
            out_.normals.clear();
        if (!anyUv_)
            out_.uv.clear();
        if (out_.skippedPrimitives > 0)
            out_.warnings << QStringLiteral("%1 point or line primitives were skipped")
                                 .arg(out_.skippedPrimitives);
        return std::move(out_);
    }

private:
    static constexpr int kMaxDepth = 64;

    void visit(int index, const Eigen::Matrix4d& parent, int depth) {
        if (index < 0 || std::size_t(index) >= model_.nodes.size())
            throw Failure{QStringLiteral("the scene names node %1, the file has %2")
                              .arg(index)
                              .arg(model_.nodes.size())};
        if (depth > kMaxDepth)
            throw Failure{QStringLiteral("the node hierarchy is deeper than %1").arg(kMaxDepth)};
        if (onPath_[std::size_t(index)])
            throw Failure{QStringLiteral("node %1 is its own ancestor").arg(index)};
        const tinygltf::Node& node = model_.nodes[std::size_t(index)];
        const Eigen::Matrix4d world = parent * localTransform(node, index);
        onPath_[std::size_t(index)] = 1;
        if (node.mesh >= 0)
            addMesh(node.mesh, world);
        for (int child : node.children)
            visit(child, world, depth + 1);
        onPath_[std::size_t(index)] = 0;
    }

    void addMesh(int index, const Eigen::Matrix4d& world) {
        if (std::size_t(index) >= model_.meshes.size())
            throw Failure{QStringLiteral("a node names mesh %1, the file has %2")
                              .arg(index)
                              .arg(model_.meshes.size())};
        const std::size_t before = out_.indices.size();
        std::size_t primitive = 0;
        for (const tinygltf::Primitive& p : model_.meshes[std::size_t(index)].primitives)
            addPrimitive(p, index, primitive++, world);
        if (out_.indices.size() > before)
            ++out_.meshes;
    }

    void addPrimitive(const tinygltf::Primitive& p, int mesh, std::size_t number,
                      const Eigen::Matrix4d& world) {
        const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
        if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
            mode != TINYGLTF_MODE_TRIANGLE_FAN) {
            ++out_.skippedPrimitives;
            return;
        }
        const QString where = QStringLiteral("mesh %1 primitive %2").arg(mesh).arg(number);
        const auto position = p.attributes.find("POSITION");
        if (position == p.attributes.end())
            throw Failure{where + QStringLiteral(" has no POSITION")};
        const AccessorView positions = viewOf(model_, position->second, "POSITION");
        if (positions.components != 3 || positions.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
            throw Failure{where + QStringLiteral("'s POSITION is not three floats (quantized "
                                                 "positions are not read)")};
        std::optional<AccessorView> normals, uv;
        if (const auto n = p.attributes.find("NORMAL"); n != p.attributes.end()) {
            normals = viewOf(model_, n->second, "NORMAL");
            if (normals->components != 3 || normals->count != positions.count)
                throw Failure{where + QStringLiteral("'s NORMAL does not match its POSITION")};
        }
        if (const auto t = p.attributes.find("TEXCOORD_0"); t != p.attributes.end()) {
            uv = viewOf(model_, t->second, "TEXCOORD_0");
            if (uv->components != 2 || uv->count != positions.count)
                throw Failure{where + QStringLiteral("'s TEXCOORD_0 does not match its POSITION")};
        }
        // The corners, as indices into this primitive's vertices.
        std::optional<AccessorView> indexView;
        std::size_t corners = positions.count;
        if (p.indices >= 0) {
            indexView = viewOf(model_, p.indices, "indices");
            if (indexView->components != 1 ||
                (indexView->componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                 indexView->componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                 indexView->componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
                throw Failure{where + QStringLiteral("'s indices are not unsigned integers")};
            corners = indexView->count;
        }
        const std::uint64_t triangles =
            mode == TINYGLTF_MODE_TRIANGLES ? corners / 3 : (corners >= 3 ? corners - 2 : 0);
        triangles_ += triangles;
        if (triangles_ > maxTriangles_)
            throw Failure{
                QStringLiteral("the file holds more than %1 triangles").arg(maxTriangles_)};
        // Vertices need no bytes where an accessor has no buffer view (zeros): bounded here.
        vertices_ += positions.count;
        if (vertices_ > 3 * maxTriangles_ + 3 ||
            vertices_ > std::numeric_limits<std::uint32_t>::max())
            throw Failure{
                QStringLiteral("the file holds more than %1 vertices")
                    .arg(std::min<std::uint64_t>(3 * maxTriangles_ + 3,
                                                 std::numeric_limits<std::uint32_t>::max()))};

        const auto first = static_cast<std::uint32_t>(out_.positions.size() / 3);
        const Eigen::Matrix3d linear = world.topLeftCorner<3, 3>();
        const Eigen::Vector3d offset = world.topRightCorner<3, 1>();
        Eigen::Matrix3d normalMatrix = linear.inverse().transpose();
        if (!normalMatrix.allFinite())
            normalMatrix = Eigen::Matrix3d::Identity(); // a degenerate transform: its area is 0
        reserveGrowing(out_.positions, 3 * positions.count);
        for (std::size_t v = 0; v < positions.count; ++v) {
            const Eigen::Vector3d local(component(positions, v, 0), component(positions, v, 1),
                                        component(positions, v, 2));
            const Eigen::Vector3d q = linear * local + offset;
            if (!q.allFinite() ||
                q.cwiseAbs().maxCoeff() > double(std::numeric_limits<float>::max()))
                throw Failure{where + QStringLiteral(" vertex %1 is not a finite float").arg(v)};
            for (int c = 0; c < 3; ++c)
                out_.positions.push_back(float(q[c]));
        }
        out_.normals.resize(out_.positions.size(), 0.0f);
        if (normals) {
            anyNormals_ = true;
            for (std::size_t v = 0; v < positions.count; ++v) {
                Eigen::Vector3d n = normalMatrix * Eigen::Vector3d(component(*normals, v, 0),
                                                                   component(*normals, v, 1),
                                                                   component(*normals, v, 2));
                n = (n.allFinite() && n.norm() > 0.0) ? n.normalized() : Eigen::Vector3d::Zero();
                for (int c = 0; c < 3; ++c)
                    out_.normals[3 * (first + v) + std::size_t(c)] = float(n[c]);
            }
        }
        out_.uv.resize(out_.positions.size() / 3 * 2, 0.0f);
        if (uv) {
            anyUv_ = true;
            for (std::size_t v = 0; v < positions.count; ++v)
                for (int c = 0; c < 2; ++c) {
                    const double t = component(*uv, v, c);
                    out_.uv[2 * (first + v) + std::size_t(c)] = std::isfinite(t) ? float(t) : 0.f;
                }
        }
        auto corner = [&](std::size_t k) -> std::uint32_t {
            const double index = indexView ? component(*indexView, k, 0) : double(k);
            if (index >= double(positions.count))
                throw Failure{where + QStringLiteral(" corner %1 names vertex %2, it has %3")
                                          .arg(k)
                                          .arg(std::uint64_t(index))
                                          .arg(positions.count)};
            return first + static_cast<std::uint32_t>(index);
        };
        const bool mirrored = linear.determinant() < 0.0; // the spec: turn the winding back
        auto triangle = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
            if (mirrored)
                std::swap(b, c);
            out_.indices.insert(out_.indices.end(), {a, b, c});
        };
        reserveGrowing(out_.indices, 3 * triangles);
        if (mode == TINYGLTF_MODE_TRIANGLES) {
            for (std::size_t k = 0; k + 2 < corners; k += 3)
                triangle(corner(k), corner(k + 1), corner(k + 2));
        } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
            for (std::size_t k = 0; k + 2 < corners; ++k) {
                if (k % 2 == 0)
                    triangle(corner(k), corner(k + 1), corner(k + 2));
                else
                    triangle(corner(k + 1), corner(k), corner(k + 2));
            }
        } else {
            const std::uint32_t hub = corners > 0 ? corner(0) : 0;
            for (std::size_t k = 1; k + 1 < corners; ++k)
                triangle(hub, corner(k), corner(k + 1));
        }
    }

    const tinygltf::Model& model_;
    std::uint64_t maxTriangles_;
    std::uint64_t triangles_ = 0;
    std::uint64_t vertices_ = 0;
    std::vector<char> onPath_;
    bool anyNormals_ = false;
    bool anyUv_ = false;
    GltfMesh out_;
};

} // namespace

bool looksLikeGlb(const char* data, std::size_t size) {
    return size >= 4 && std::memcmp(data, "glTF", 4) == 0;
}

std::optional<GltfMesh> parseGltf(const char* data, std::size_t size, const QString& folder,
                                  std::uint64_t maxTriangles, std::uint64_t maxFileBytes,
                                  QString* error) {
    auto fail = [&](const QString& message) -> std::optional<GltfMesh> {
        if (error)
            *error = message;
        return std::nullopt;
    };
    if (size > std::numeric_limits<unsigned int>::max())
        return fail(QStringLiteral("the file is too large for the glTF reader"));
    FileAccess access;
    access.folder = folder.isEmpty() ? QString() : QFileInfo(folder).canonicalFilePath();
    access.maxBytes = maxFileBytes;
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(&skipImage, nullptr);
    tinygltf::FsCallbacks fs{&fileExists, &expandFilePath, &readWholeFile, &writeWholeFile,
                             &access};
    loader.SetFsCallbacks(fs);
    tinygltf::Model model;
    std::string err, warn;
    bool loaded = false;
    const std::string base = access.folder.toStdString();
    try {
        loaded = looksLikeGlb(data, size)
                     ? loader.LoadBinaryFromMemory(&model, &err, &warn,
                                                   reinterpret_cast<const unsigned char*>(data),
                                                   static_cast<unsigned int>(size), base)
                     : loader.LoadASCIIFromString(&model, &err, &warn, data,
                                                  static_cast<unsigned int>(size), base);
    } catch (const std::bad_alloc&) {
        throw;
    } catch (const std::exception& e) {
        return fail(QStringLiteral("not a readable glTF: %1").arg(firstLine(e.what())));
    }
    if (!loaded) {
        if (!access.refused.isEmpty())
            return fail(folder.isEmpty()
                            ? QStringLiteral("the glTF's buffer '%1' is an external file, which "
                                             "is not read from memory (use a .glb)")
                                  .arg(access.refused)
                            : QStringLiteral("the glTF's buffer '%1' cannot be read (it must be "
                                             "a file in the glTF's folder, within the size "
                                             "limit)")
                                  .arg(access.refused));
        return fail(
            QStringLiteral("not a readable glTF: %1")
                .arg(err.empty() ? QStringLiteral("the loader gave no reason") : firstLine(err)));
    }
    if (!model.asset.version.empty() && model.asset.version[0] != '2')
        return fail(QStringLiteral("the file is glTF %1; glTF 2.0 is read (convert it, e.g. with "
                                   "Blender)")
                        .arg(QString::fromStdString(model.asset.version).left(8)));
    for (const std::string& required : model.extensionsRequired) {
        if (required == "KHR_draco_mesh_compression" || required == "EXT_meshopt_compression")
            return fail(QStringLiteral("the glTF's meshes are compressed (%1), which is not "
                                       "read here: export it without mesh compression")
                            .arg(QString::fromStdString(required)));
        if (required == "KHR_mesh_quantization")
            return fail(QStringLiteral("the glTF's positions are quantized "
                                       "(KHR_mesh_quantization), which is not read here"));
    }
    try {
        GltfMesh mesh = Reader(model, maxTriangles).read();
        if (!warn.empty())
            mesh.warnings << QStringLiteral("glTF: %1").arg(firstLine(warn));
        return mesh;
    } catch (const Failure& failure) {
        return fail(failure.message);
    }
}

} // namespace interchange::detail
