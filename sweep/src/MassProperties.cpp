// MassProperties: Eberly's "Polyhedral Mass Properties (Revisited)": the volume integrals of
// 1, x, y, z, x^2, y^2, z^2, xy, yz, zx over a closed mesh reduce by the divergence theorem to
// sums over its triangles. Vertices are shifted to their mean first so the sums of large
// coordinates do not cancel; everything is accumulated in double precision.
#include "sweep/MassProperties.h"

#include <array>

namespace sweep {

namespace {

void subexpressions(double w0, double w1, double w2, double& f1, double& f2, double& f3, double& g0,
                    double& g1, double& g2) {
    const double temp0 = w0 + w1;
    f1 = temp0 + w2;
    const double temp1 = w0 * w0;
    const double temp2 = temp1 + w1 * temp0;
    f2 = temp2 + w2 * f1;
    f3 = w0 * temp1 + w1 * temp2 + w2 * f2;
    g0 = f2 + w0 * (f1 + w0);
    g1 = f2 + w1 * (f1 + w1);
    g2 = f2 + w2 * (f1 + w2);
}

} // namespace

MassProperties computeMassProperties(const TriangleMesh& mesh, double density) {
    MassProperties out;
    const std::size_t nv = mesh.vertexCount();
    if (nv == 0 || mesh.triangleCount() == 0)
        return out;
    Vec3 ref = Vec3::Zero();
    for (std::size_t i = 0; i < nv; ++i)
        ref += Vec3(mesh.positions[3 * i], mesh.positions[3 * i + 1], mesh.positions[3 * i + 2]);
    ref /= double(nv);
    auto vertex = [&](std::uint32_t i) {
        return Vec3(double(mesh.positions[3 * std::size_t(i)]) - ref.x(),
                    double(mesh.positions[3 * std::size_t(i) + 1]) - ref.y(),
                    double(mesh.positions[3 * std::size_t(i) + 2]) - ref.z());
    };
    std::array<double, 10> intg{};
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        const Vec3 p0 = vertex(mesh.indices[3 * t]), p1 = vertex(mesh.indices[3 * t + 1]),
                   p2 = vertex(mesh.indices[3 * t + 2]);
        const Vec3 d = (p1 - p0).cross(p2 - p0);
        double f1x, f2x, f3x, g0x, g1x, g2x, f1y, f2y, f3y, g0y, g1y, g2y, f1z, f2z, f3z, g0z, g1z,
            g2z;
        subexpressions(p0.x(), p1.x(), p2.x(), f1x, f2x, f3x, g0x, g1x, g2x);
        subexpressions(p0.y(), p1.y(), p2.y(), f1y, f2y, f3y, g0y, g1y, g2y);
        subexpressions(p0.z(), p1.z(), p2.z(), f1z, f2z, f3z, g0z, g1z, g2z);
        intg[0] += d.x() * f1x;
        intg[1] += d.x() * f2x;
        intg[2] += d.y() * f2y;
        intg[3] += d.z() * f2z;
        intg[4] += d.x() * f3x;
        intg[5] += d.y() * f3y;
        intg[6] += d.z() * f3z;
        intg[7] += d.x() * (p0.y() * g0x + p1.y() * g1x + p2.y() * g2x);
        intg[8] += d.y() * (p0.z() * g0y + p1.z() * g1y + p2.z() * g2y);
        intg[9] += d.z() * (p0.x() * g0z + p1.x() * g1z + p2.x() * g2z);
    }
    static constexpr std::array<double, 10> mult = {1.0 / 6,   1.0 / 24, 1.0 / 24, 1.0 / 24,
                                                    1.0 / 60,  1.0 / 60, 1.0 / 60, 1.0 / 120,
                                                    1.0 / 120, 1.0 / 120};
    for (std::size_t i = 0; i < 10; ++i)
        intg[i] *= mult[i];
    const double volume = intg[0];
    out.volume = volume;
    out.mass = volume * density;
    if (volume == 0.0)
        return out;
    const Vec3 c(intg[1] / volume, intg[2] / volume, intg[3] / volume);
    out.centerOfMass = c + ref;
    Mat3 I;
    I(0, 0) = intg[5] + intg[6] - volume * (c.y() * c.y() + c.z() * c.z());
    I(1, 1) = intg[4] + intg[6] - volume * (c.z() * c.z() + c.x() * c.x());
    I(2, 2) = intg[4] + intg[5] - volume * (c.x() * c.x() + c.y() * c.y());
    I(0, 1) = I(1, 0) = -(intg[7] - volume * c.x() * c.y());
    I(1, 2) = I(2, 1) = -(intg[8] - volume * c.y() * c.z());
    I(0, 2) = I(2, 0) = -(intg[9] - volume * c.z() * c.x());
    out.inertia = density * I;
    return out;
}

} // namespace sweep
