// HoopSolid: the public face of the SweepSurface library — a profile swept along a main curve,
// with the mesh, surface evaluation, mass properties and collision approximation the rest of
// StringSculpt needs. Units are millimetres (and grams per cubic millimetre for density).
// Eigen only: no Qt, no VTK.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace sweep {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

/// Thrown for input the library cannot sweep (too few points, NaN, zero size...). The message
/// says what is wrong in words a user can act on.
class SweepError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// The main curve of a hoop: a predefined shape with size parameters, or a curve through points.
struct CurveSpec {
    enum class Kind {
        Circle,         // width = diameter
        Ellipse,        // width x height (full axes)
        Rectangle,      // width x height, cornerRadius fillet
        Triangle,       // equilateral-ish: width = base, height = height, cornerRadius fillet
        RegularPolygon, // sides, width = circumscribed diameter, cornerRadius fillet
        Superellipse,   // width x height, exponent (2 = ellipse, large = rectangle-like)
        LineSegment,    // width = length, along local x, open
        Polyline,       // points, closed flag, cornerRadius fillet
        CatmullRom,     // centripetal Catmull-Rom through points, closed flag
        BSpline,        // uniform cubic B-spline with points as control points, closed flag
        Freehand        // noisy stroke points: smoothed, then interpolated; closed flag
    };
    Kind kind = Kind::Circle;
    double width = 200.0;
    double height = 200.0;
    double cornerRadius = 0.0;
    int sides = 6;
    double exponent = 4.0;
    std::vector<Vec3> points;    // for Polyline / CatmullRom / BSpline / Freehand
    bool closed = true;          // ignored by predefined shapes (all closed except LineSegment)
    int smoothingIterations = 3; // Freehand only
};

/// The profile (cross-section) swept along the curve, in the frame's (normal, binormal) plane.
struct ProfileSpec {
    enum class Kind { Circle, Ellipse, Rectangle, Triangle, Polyline };
    Kind kind = Kind::Circle;
    double width = 8.0; // diameter for Circle
    double height = 8.0;
    std::vector<Vec2> points; // closed polyline for Kind::Polyline (counter-clockwise)
    int segments = 24;        // sides of a round profile
    double scaleStart = 1.0;  // profile scale along the curve, linear from start to end
    double scaleEnd = 1.0;
    double twistStartDeg = 0.0; // twist about the tangent, linear from start to end
    double twistEndDeg = 0.0;
};

/// How the ends of an open hoop are closed. Round: a dome (a hemisphere for a circular profile),
/// watertight with smooth normals. Flat: a fan over the end ring (watertight; the rim vertices
/// keep their side normals).
enum class CapStyle { Round, Flat };

struct SweepOptions {
    double chordTolerance = 0.05; // mm: max distance of the sampled centreline from the curve
    int minSamples = 16;
    int maxSamples = 20000;
    CapStyle caps = CapStyle::Round; // open curves only
    /// Preferred binormal ("up") of the first frame; zero = the curve's plane normal (or a world
    /// axis for straight curves).
    Vec3 up = Vec3::Zero();
};

/// Indexed triangle mesh with per-vertex normals and (u = arc length mm, v = profile angle rad)
/// kept per vertex. Triangles are counter-clockwise seen from outside.
struct TriangleMesh {
    std::vector<float> positions;       // xyz per vertex
    std::vector<float> normals;         // xyz per vertex
    std::vector<float> uv;              // (u, v) per vertex
    std::vector<std::uint32_t> indices; // 3 per triangle
    std::size_t vertexCount() const { return positions.size() / 3; }
    std::size_t triangleCount() const { return indices.size() / 3; }
};

struct Frame {
    Vec3 origin = Vec3::Zero();
    Vec3 tangent = Vec3::UnitX();
    Vec3 normal = Vec3::UnitY();
    Vec3 binormal = Vec3::UnitZ();
};

struct SurfacePoint {
    Vec3 position = Vec3::Zero();
    Vec3 normal = Vec3::UnitZ(); // outward surface normal
    Frame frame;                 // the swept frame at that arc length (twist applied)
};

struct MassProperties {
    double volume = 0.0; // mm^3
    double mass = 0.0;   // g (density in g/mm^3)
    Vec3 centerOfMass = Vec3::Zero();
    Mat3 inertia = Mat3::Zero(); // g*mm^2 about the centre of mass, in local axes
};

/// A collision primitive: a capsule from a to b of radius r (a sphere when a == b).
struct Capsule {
    Vec3 a = Vec3::Zero();
    Vec3 b = Vec3::Zero();
    double radius = 0.0;
};

class HoopSolid {
public:
    /// Builds the solid; throws SweepError on bad input.
    static HoopSolid build(const CurveSpec& curve, const ProfileSpec& profile,
                           const SweepOptions& options = {});
    /// A rigid part from a given closed triangle mesh (an imported mesh part, mm, hoop-local).
    /// Throws SweepError with sweep::meshProblem()'s sentence when the mesh is not a closed,
    /// outward-oriented solid. Normals are kept as given (none: drawn flat; sweep::vertexNormals
    /// makes smooth ones); uv is dropped.
    /// A mesh part has no centreline: centreline() and frames() are empty, length() is 0,
    /// closed() is true, and evaluate(), frameAt(), sweptFrameAt() and scaleAt() throw
    /// SweepError ("... has no centreline ..."). mesh(), massProperties() and
    /// collisionApproximation() work as for a swept hoop.
    static HoopSolid fromMesh(TriangleMesh mesh);

    /// True for a solid made by fromMesh().
    bool isMesh() const;

    double length() const; // centreline arc length, mm
    bool closed() const;
    const std::vector<Vec3>& centreline() const; // sampled points (closed: last != first)
    const std::vector<Frame>& frames() const;    // one per centreline sample, seam-corrected

    /// Point on the surface at arc length s (mm, wrapped for closed curves, clamped for open)
    /// and profile angle v (radians, 0 = frame normal direction, counter-clockwise towards
    /// binormal).
    SurfacePoint evaluate(double s, double v) const;
    /// Rotation-minimizing frame on the centreline at arc length s (seam-corrected, no twist).
    Frame frameAt(double s) const;
    /// frameAt(s) turned by the profile twist at s: the frame the profile is drawn in.
    Frame sweptFrameAt(double s) const;
    /// Profile scale at arc length s.
    double scaleAt(double s) const;
    /// Closed curves: the rotation-minimizing frame's closing angle (rad) that was distributed
    /// along the curve so the solid closes without a seam. 0 for open curves.
    double seamAngle() const;

    const TriangleMesh& mesh() const;
    MassProperties massProperties(double densityGPerMm3) const;
    /// Capsules along the centreline whose union deviates from the swept solid by at most
    /// maxDeviation mm (reported through achievedDeviation when given). A mesh part gets spheres
    /// and capsules covering its surface (sweep::meshCollisionApproximation), at most
    /// kMaxMeshCollisionPrimitives of them; its achieved deviation may then exceed maxDeviation.
    std::vector<Capsule> collisionApproximation(double maxDeviation,
                                                double* achievedDeviation = nullptr) const;

private:
    struct Data;
    std::shared_ptr<const Data> d_;
};

} // namespace sweep
