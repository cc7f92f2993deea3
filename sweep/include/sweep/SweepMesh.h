// SweepMesh: the mesh writer behind every hoop. It turns rings (a frame, a scale and an arc
// length per centreline sample) and a Profile into positions, normals, (u, v) and triangle
// indices in caller-owned arrays, with no per-vertex allocation; sweepPolyline() is the lean hot
// path for a bare sampled polyline; IncrementalStrokeSweeper grows a stroke's mesh ring by ring
// as points arrive. Triangles are counter-clockwise seen from outside.
#pragma once

#include "sweep/HoopSolid.h"
#include "sweep/Profiles.h"
#include "sweep/RotationMinimizingFrames.h"

#include <cstdint>
#include <vector>

namespace sweep {

/// One ring of the swept mesh: the profile's frame (twist applied) at a centreline sample.
struct SweepRing {
    Vec3 origin = Vec3::Zero();
    Vec3 tangent = Vec3::UnitX();
    Vec3 normal = Vec3::UnitY();
    Vec3 binormal = Vec3::UnitZ();
    double scale = 1.0;     // profile scale
    double scaleRate = 0.0; // d(scale)/d(arc length), tilts the normals of a tapering solid
    double u = 0.0;         // arc length, mm
    /// Sharp corner of the curve: the ring is stretched by miterStretch (1 / cos(turn / 2)) along
    /// miterDirection (unit, in the ring plane, towards the outgoing side) so the straight tubes
    /// on either side meet exactly on the bisector plane. Stretch 1 = no corner.
    Vec3 miterDirection = Vec3::Zero();
    double miterStretch = 1.0;
};

/// Caller-owned output arrays, sized by sweptMeshSize(): 3 floats per vertex for positions and
/// normals, 2 for uv (may be null), 3 uint32 per triangle.
struct SweepBuffers {
    float* positions = nullptr;
    float* normals = nullptr;
    float* uv = nullptr;
    std::uint32_t* indices = nullptr;
};

struct SweepSize {
    std::size_t vertexCount = 0;
    std::size_t triangleCount = 0;
};

/// Number of dome rings (besides the rim and the tip) of a round cap for a profile of this size.
int roundCapRings(std::size_t profileSize);
SweepSize sweptMeshSize(std::size_t ringCount, bool closed, std::size_t profileSize, CapStyle caps);

/// Writes the whole mesh: ring vertices first (ring i, profile vertex j at i*m + j), then cap
/// vertices (open only). Closed meshes wrap the last ring to the first.
SweepSize writeSweptMesh(const SweepRing* rings, std::size_t ringCount, bool closed,
                         const Profile& profile, CapStyle caps, const SweepBuffers& out);

/// Reusable scratch for sweepPolyline (keeps repeated sweeps allocation-free).
struct SweepScratch {
    std::vector<Vec3> tangents;
    std::vector<SweepRing> rings; // the frames (seam-corrected), one per point
    std::vector<double> arcLengths;
};

/// Hot path: sweeps the profile along a bare sampled polyline (tangents estimated, rotation-
/// minimizing frames, seam-corrected when closed) into preallocated arrays. Throws SweepError
/// for fewer than 2 (closed: 3) points or non-finite points.
SweepSize sweepPolyline(const Vec3* points, std::size_t count, bool closed, const Profile& profile,
                        const SweepBuffers& out, CapStyle caps = CapStyle::Round,
                        SweepScratch* scratch = nullptr, const Vec3& up = Vec3::Zero());
/// Convenience: the same into a TriangleMesh (resized as needed).
void sweepPolyline(const std::vector<Vec3>& points, bool closed, const Profile& profile,
                   TriangleMesh& mesh, CapStyle caps = CapStyle::Round,
                   const Vec3& up = Vec3::Zero());

struct StrokeOptions {
    double minSpacing = 0.25; // mm: points closer than this to the last kept point are dropped
    double smoothing = 0.0;   // 0..1: exponential smoothing of incoming points (hand jitter)
    CapStyle caps = CapStyle::Round;
    Vec3 up = Vec3::Zero(); // preferred binormal of the first frame
};

/// Sweeps a stroke while it is being drawn. Each accepted point fixes the tangent of the point
/// before it and appends that point's ring and one strip of triangles: constant cost per point.
/// The ring of the newest point is only written by closedMesh().
class IncrementalStrokeSweeper {
public:
    explicit IncrementalStrokeSweeper(Profile profile, const StrokeOptions& options = {});
    /// Reserves (and pre-touches) room for a stroke of this many points: appends up to it never
    /// reallocate or page-fault.
    void reserve(std::size_t points);
    /// Returns false when the point was dropped (not finite or closer than minSpacing).
    bool append(const Vec3& point);
    std::size_t pointCount() const { return points_.size(); }
    const std::vector<Vec3>& points() const { return points_; }
    const RotationMinimizingFrames& frames() const { return state_.frames; }
    /// Rings and side strips so far, with the start cap once the first ring exists (not closed).
    const TriangleMesh& partialMesh() const { return state_.mesh; }
    /// Watertight mesh of the whole stroke so far: partial mesh + last ring + end cap.
    TriangleMesh closedMesh() const;

private:
    struct State {
        TriangleMesh mesh;
        RotationMinimizingFrames frames;
        double length = 0.0;
        std::uint32_t lastRingBase = 0;
    };
    void emitRing(std::size_t index, const Vec3& tangent, State& state) const;

    Profile profile_;
    StrokeOptions options_;
    std::vector<Vec3> points_;
    Vec3 smoothed_ = Vec3::Zero();
    State state_;
};

} // namespace sweep
