// GlbWriter: glTF 2.0 binary through tinygltf, one buffer (see GlbWriter.h).
#include "GlbWriter.h"

#include "interchange/Export.h"

#include <tiny_gltf.h>

#include <QFile>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>

namespace interchange::detail {

namespace {

constexpr int kArrayBuffer = 34962;        // ARRAY_BUFFER (vertex attributes)
constexpr int kElementArrayBuffer = 34963; // ELEMENT_ARRAY_BUFFER (indices)

bool isLines(const ExportPart& part) {
    return !part.lines.empty();
}

const std::vector<std::uint32_t>& indicesOf(const ExportPart& part) {
    return isLines(part) ? part.lines : part.mesh.indices;
}

bool writable(const ExportPart& part) {
    return part.mesh.vertexCount() > 0 && !indicesOf(part).empty();
}

/// Bytes one part takes in the buffer: positions, normals (triangles only), indices; all
/// multiples of 4, so every view and accessor stays 4-byte aligned.
std::uint64_t bytesOf(const ExportPart& part) {
    const std::uint64_t vec3 = 12ull * part.mesh.vertexCount();
    return vec3 + (isLines(part) ? 0 : vec3) + 4ull * indicesOf(part).size();
}

/// The glb container: 12 bytes of header, 8 per chunk, the JSON (small here) padded to 4.
constexpr std::uint64_t kGlbOverhead = 12 + 8 + 8 + 4;
constexpr std::uint64_t kJsonAllowance = 64ull << 20;

class BufferBuilder {
public:
    BufferBuilder(tinygltf::Model& model, std::vector<unsigned char>& data)
        : model_(model), data_(data) {}

    /// Appends `bytes` as a new buffer view and returns its index.
    int view(const void* bytes, std::size_t size, int target) {
        tinygltf::BufferView v;
        v.buffer = 0;
        v.byteOffset = data_.size();
        v.byteLength = size;
        v.target = target;
        const auto* begin = static_cast<const unsigned char*>(bytes);
        data_.insert(data_.end(), begin, begin + size);
        model_.bufferViews.push_back(std::move(v));
        return static_cast<int>(model_.bufferViews.size() - 1);
    }

    int accessor(int view, int componentType, int type, std::size_t count,
                 std::vector<double> min = {}, std::vector<double> max = {}) {
        tinygltf::Accessor a;
        a.bufferView = view;
        a.byteOffset = 0;
        a.componentType = componentType;
        a.type = type;
        a.count = count;
        a.minValues = std::move(min);
        a.maxValues = std::move(max);
        model_.accessors.push_back(std::move(a));
        return static_cast<int>(model_.accessors.size() - 1);
    }

private:
    tinygltf::Model& model_;
    std::vector<unsigned char>& data_;
};

tinygltf::Material materialOf(const ExportPart& part) {
    tinygltf::Material m;
    m.name = (part.name + QStringLiteral("_material")).toStdString();
    const double alpha = part.colour.alphaF();
    m.pbrMetallicRoughness.baseColorFactor = {srgbToLinear(part.colour.redF()),
                                              srgbToLinear(part.colour.greenF()),
                                              srgbToLinear(part.colour.blueF()), alpha};
    m.pbrMetallicRoughness.metallicFactor = 0.0; // painted wood, plastic, string: no metal
    m.pbrMetallicRoughness.roughnessFactor = 1.0;
    m.emissiveFactor = {0.0, 0.0, 0.0};
    m.alphaMode = alpha < 1.0 ? "BLEND" : "OPAQUE";
    return m;
}

} // namespace

QString writeGlb(const std::vector<ExportPart>& parts, const QString& path) {
    std::uint64_t total = 0;
    for (const ExportPart& part : parts)
        if (writable(part))
            total += bytesOf(part);
    if (total == 0) // glTF buffers and accessors hold at least one byte and element
        return QStringLiteral("cannot export '%1': nothing to export (no part has vertices)")
            .arg(path);
    // glb stores its lengths in 32 bits (glTF 2.0, 4.4.3): the whole file must stay under 4 GiB.
    if (total + kGlbOverhead + kJsonAllowance > std::numeric_limits<std::uint32_t>::max())
        return QStringLiteral("cannot export '%1': %2 MB of geometry is more than a glb file can "
                              "hold (4 GiB); export the strings as lines or leave them out, or "
                              "choose OBJ or STL")
            .arg(path)
            .arg(double(total) / 1048576.0, 0, 'f', 0);

    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "StringSculpt";
    model.buffers.resize(1);
    std::vector<unsigned char>& data = model.buffers[0].data;
    data.reserve(static_cast<std::size_t>(total));
    BufferBuilder buffer(model, data);

    tinygltf::Node root;
    root.name = "StringSculpt";
    for (const ExportPart& part : parts) {
        if (!writable(part))
            continue;
        const std::size_t n = part.mesh.vertexCount();
        const std::vector<float>& p = part.mesh.positions;
        std::vector<double> min(3, std::numeric_limits<double>::infinity());
        std::vector<double> max(3, -std::numeric_limits<double>::infinity());
        for (std::size_t v = 0; v < n; ++v)
            for (int k = 0; k < 3; ++k) {
                min[k] = std::min(min[k], double(p[3 * v + k]));
                max[k] = std::max(max[k], double(p[3 * v + k]));
            }
        tinygltf::Primitive primitive;
        primitive.attributes["POSITION"] = buffer.accessor(
            buffer.view(p.data(), 12 * n, kArrayBuffer), TINYGLTF_COMPONENT_TYPE_FLOAT,
            TINYGLTF_TYPE_VEC3, n, std::move(min), std::move(max));
        if (!isLines(part)) {
            const std::vector<float>* normals = &part.mesh.normals;
            std::vector<float> up;
            if (normals->size() < 3 * n) { // a part without normals: +z, as Assimp's path did
                up.resize(3 * n, 0.0f);
                for (std::size_t v = 0; v < n; ++v)
                    up[3 * v + 2] = 1.0f;
                normals = &up;
            }
            primitive.attributes["NORMAL"] =
                buffer.accessor(buffer.view(normals->data(), 12 * n, kArrayBuffer),
                                TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n);
        }
        const std::vector<std::uint32_t>& indices = indicesOf(part);
        primitive.indices = buffer.accessor(
            buffer.view(indices.data(), 4 * indices.size(), kElementArrayBuffer),
            TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, indices.size());
        primitive.mode = isLines(part) ? TINYGLTF_MODE_LINE : TINYGLTF_MODE_TRIANGLES;
        primitive.material = static_cast<int>(model.materials.size());
        model.materials.push_back(materialOf(part));

        tinygltf::Mesh mesh;
        mesh.name = part.name.toStdString();
        mesh.primitives.push_back(std::move(primitive));
        model.meshes.push_back(std::move(mesh));
        tinygltf::Node node;
        node.name = part.name.toStdString();
        node.mesh = static_cast<int>(model.meshes.size() - 1);
        model.nodes.push_back(std::move(node));
        root.children.push_back(static_cast<int>(model.nodes.size())); // root goes first below
    }
    // The root first (index 0), its children after it: shift the children's indices by one.
    model.nodes.insert(model.nodes.begin(), std::move(root));
    tinygltf::Scene scene;
    scene.nodes = {0};
    model.scenes.push_back(std::move(scene));
    model.defaultScene = 0;

    auto failed = [&] {
        return QStringLiteral("cannot write '%1': %2")
            .arg(path, QString::fromLocal8Bit(std::strerror(errno)));
    };
    errno = 0;
    std::ofstream out(QFile::encodeName(path).toStdString(),
                      std::ios::binary | std::ios::out | std::ios::trunc);
    if (!out.is_open())
        return failed();
    tinygltf::TinyGLTF writer;
    const bool written = writer.WriteGltfSceneToStream(&model, out, false, true);
    out.close(); // tinygltf does not check its writes: the stream's state does
    if (!written || out.fail())
        return failed();
    return {};
}

} // namespace interchange::detail
