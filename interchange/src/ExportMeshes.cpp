// ExportMeshes: hoops, strings and hook ropes as world-space parts (see ExportMeshes.h).
#include "interchange/ExportMeshes.h"

#include <cmath>
#include <numbers>

namespace interchange {

namespace {

using Vec3 = Eigen::Vector3d;

void pushVec(std::vector<float>& v, const Vec3& p) {
    v.push_back(static_cast<float>(p.x()));
    v.push_back(static_cast<float>(p.y()));
    v.push_back(static_cast<float>(p.z()));
}

QString safeName(QString text) {
    for (QChar& c : text)
        if (!c.isLetterOrNumber() && c != QLatin1Char('_') && c != QLatin1Char('-'))
            c = QLatin1Char('_');
    return text.left(40);
}

void appendLine(ExportPart& part, const Vec3& a, const Vec3& b) {
    const auto base = static_cast<std::uint32_t>(part.mesh.vertexCount());
    pushVec(part.mesh.positions, a);
    pushVec(part.mesh.positions, b);
    const Vec3 d = (b - a).normalized();
    pushVec(part.mesh.normals, d);
    pushVec(part.mesh.normals, d);
    part.lines.push_back(base);
    part.lines.push_back(base + 1);
}

} // namespace

std::size_t tubeVertexCount(int sides) {
    return static_cast<std::size_t>(sides) * 4;
}
std::size_t tubeTriangleCount(int sides) {
    return static_cast<std::size_t>(sides) * 2 + (sides - 2) * 2;
}

void appendTube(sweep::TriangleMesh& mesh, const Vec3& a, const Vec3& b, double radius, int sides) {
    const Vec3 axis = (b - a).normalized();
    // Any unit vector perpendicular to the axis, then a right-handed (u, w, axis) frame.
    const Vec3 helper = std::abs(axis.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
    const Vec3 u = axis.cross(helper).normalized();
    const Vec3 w = axis.cross(u);
    const auto base = static_cast<std::uint32_t>(mesh.vertexCount());
    const auto n = static_cast<std::uint32_t>(sides);
    std::vector<Vec3> radial(sides);
    for (int k = 0; k < sides; ++k) {
        const double t = 2.0 * std::numbers::pi * k / sides;
        radial[k] = std::cos(t) * u + std::sin(t) * w;
    }
    // Side vertices: ring at a (0..n-1), ring at b (n..2n-1), radial normals.
    for (const Vec3& end : {a, b})
        for (int k = 0; k < sides; ++k) {
            pushVec(mesh.positions, end + radius * radial[k]);
            pushVec(mesh.normals, radial[k]);
        }
    // Cap vertices: at a (2n..3n-1) facing -axis, at b (3n..4n-1) facing +axis.
    for (int end = 0; end < 2; ++end)
        for (int k = 0; k < sides; ++k) {
            pushVec(mesh.positions, (end == 0 ? a : b) + radius * radial[k]);
            pushVec(mesh.normals, end == 0 ? Vec3(-axis) : axis);
        }
    mesh.uv.resize(mesh.vertexCount() * 2, 0.0f);
    auto tri = [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) {
        mesh.indices.push_back(base + i);
        mesh.indices.push_back(base + j);
        mesh.indices.push_back(base + k);
    };
    // (u, w, axis) is right-handed: going k -> k+1 turns counter-clockwise seen from +axis, so
    // (a_k, a_k+1, b_k+1) faces outwards.
    for (std::uint32_t k = 0; k < n; ++k) {
        const std::uint32_t k1 = (k + 1) % n;
        tri(k, k1, n + k1);
        tri(k, n + k1, n + k);
    }
    for (std::uint32_t k = 1; k + 1 < n; ++k) {
        tri(2 * n, 2 * n + k + 1, 2 * n + k); // start cap, seen from -axis
        tri(3 * n, 3 * n + k, 3 * n + k + 1); // end cap, seen from +axis
    }
}

std::vector<ExportPart> buildExportParts(const model::Document& document,
                                         const PartOptions& options) {
    std::vector<ExportPart> parts;
    const Eigen::Matrix3d linear = options.axes * options.scale;
    const Eigen::Matrix3d rotation = options.axes; // for normals (axes is a rotation)
    auto place = [&](const Vec3& world) -> Vec3 { return linear * world; };

    for (const model::Hoop& hoop : document.hoops()) {
        ExportPart part;
        part.kind = ExportPart::Kind::Hoop;
        part.name = QStringLiteral("hoop_%1").arg(hoop.id.value);
        if (!hoop.name.isEmpty())
            part.name += QLatin1Char('_') + safeName(hoop.name);
        part.colour = hoop.colour;
        const sweep::TriangleMesh& local = document.solid(hoop.id).mesh();
        const Eigen::Isometry3d pose = document.hoopTransform(hoop.id);
        const Eigen::Matrix3d normalMatrix = rotation * pose.linear();
        part.mesh.positions.reserve(local.positions.size());
        part.mesh.normals.reserve(local.positions.size());
        for (std::size_t v = 0; v < local.vertexCount(); ++v) {
            const Vec3 p(local.positions[3 * v], local.positions[3 * v + 1],
                         local.positions[3 * v + 2]);
            pushVec(part.mesh.positions, place(pose * p));
            Vec3 n = Vec3::UnitZ();
            if (local.normals.size() >= 3 * v + 3)
                n = Vec3(local.normals[3 * v], local.normals[3 * v + 1], local.normals[3 * v + 2]);
            pushVec(part.mesh.normals, (normalMatrix * n).normalized());
        }
        part.mesh.uv.assign(local.vertexCount() * 2, 0.0f);
        part.mesh.indices = local.indices;
        parts.push_back(std::move(part));
    }
    if (options.strings == StringsAs::None)
        return parts;

    const bool tubes = options.strings == StringsAs::Tubes;
    for (const model::Stringing& stringing : document.stringings()) {
        ExportPart part;
        part.kind = ExportPart::Kind::Stringing;
        part.name = QStringLiteral("stringing_%1").arg(stringing.id.value);
        if (!stringing.name.isEmpty())
            part.name += QLatin1Char('_') + safeName(stringing.name);
        part.colour = stringing.colour;
        const double radius = 0.5 * stringing.material.diameterMm * options.scale;
        for (const model::StringSegment& s : document.strings(stringing.id)) {
            if ((s.b - s.a).norm() < 1e-9)
                continue;
            if (tubes)
                appendTube(part.mesh, place(s.a), place(s.b), radius, options.tubes.sides);
            else
                appendLine(part, place(s.a), place(s.b));
        }
        if (part.mesh.vertexCount() > 0)
            parts.push_back(std::move(part));
    }

    ExportPart hooks;
    hooks.kind = ExportPart::Kind::HookStrings;
    hooks.name = QStringLiteral("hook_strings");
    hooks.colour = QColor::fromRgbF(0.35f, 0.2f, 0.1f);
    for (const model::Hook& hook : document.hooks()) {
        if (hook.kind != model::HookKind::Rope)
            continue;
        const Vec3 a = hook.position;
        const Vec3 b = document.hookAttachmentPoint(hook.id);
        if ((b - a).norm() < 1e-9)
            continue;
        if (tubes)
            appendTube(hooks.mesh, place(a), place(b),
                       0.5 * options.tubes.hookStringDiameterMm * options.scale,
                       options.tubes.sides);
        else
            appendLine(hooks, place(a), place(b));
    }
    if (hooks.mesh.vertexCount() > 0)
        parts.push_back(std::move(hooks));
    return parts;
}

} // namespace interchange
