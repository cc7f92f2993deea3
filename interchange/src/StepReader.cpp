// StepReader: STEP/IGES through OpenCASCADE, tessellated into triangles (see StepReader.h).
//
// OpenCASCADE dereferences null handles on some malformed files (fuzz_step found two:
// tests/fuzz/findings/fuzz_step). While a file is read, OCCT's own signal handlers are installed
// (OSD::SetSignal) and OCC_CATCH_SIGNALS turns such a fault into a Standard_Failure, so a broken
// file is an error message, not a crash of the editor; the previous handlers come back after.
// OCC_CONVERT_SIGNALS must be defined before Standard_ErrorHandler.hxx for that macro to act.
#ifndef OCC_CONVERT_SIGNALS // some builds pass it on the command line
#define OCC_CONVERT_SIGNALS
#endif
#include "StepReader.h"

#include <sweep/MeshSolid.h>

#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Reader.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <OSD.hxx>
#include <Poly_Triangulation.hxx>
#include <STEPControl_Reader.hxx>
#include <Standard_ErrorHandler.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <XSControl_Reader.hxx>

#include <QFile>

#include <algorithm>
#include <array>
#include <cmath>
#include <csignal>
#include <memory>
#include <mutex>

namespace interchange::detail {

void quietOpenCascade() {
    static std::once_flag once;
    std::call_once(once, [] {
        Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
    });
}

namespace {

/// OCCT's signal handlers for the life of the guard (one read at a time), the earlier ones
/// (Qt's, a sanitizer's, libFuzzer's) restored afterwards.
class OcctSignalGuard {
public:
    OcctSignalGuard() : lock_(mutex()) {
        for (size_t i = 0; i < kSignals.size(); ++i)
            sigaction(kSignals[i], nullptr, &saved_[i]);
        OSD::SetSignal(OSD_SignalMode_Set, Standard_False);
    }
    ~OcctSignalGuard() {
        for (size_t i = 0; i < kSignals.size(); ++i)
            sigaction(kSignals[i], &saved_[i], nullptr);
    }
    OcctSignalGuard(const OcctSignalGuard&) = delete;
    OcctSignalGuard& operator=(const OcctSignalGuard&) = delete;

private:
    static std::mutex& mutex() {
        static std::mutex m;
        return m;
    }
    static constexpr std::array<int, 4> kSignals = {SIGSEGV, SIGBUS, SIGFPE, SIGILL};
    std::lock_guard<std::mutex> lock_;
    std::array<struct sigaction, 4> saved_{};
};

} // namespace

bool isCadExtension(const QString& extension) {
    return extension == QLatin1String("step") || extension == QLatin1String("stp") ||
           extension == QLatin1String("iges") || extension == QLatin1String("igs");
}

std::optional<CadMesh> readCadFile(const QString& path, const QString& extension,
                                   double chordToleranceMm, std::uint64_t maxTriangles,
                                   QString* error) {
    auto fail = [&](const QString& message) -> std::optional<CadMesh> {
        if (error)
            *error = message;
        return std::nullopt;
    };
    const bool iges = extension == QLatin1String("iges") || extension == QLatin1String("igs");
    quietOpenCascade();
    CadMesh result;
    result.format =
        iges ? QStringLiteral("IGES (OpenCASCADE)") : QStringLiteral("STEP (OpenCASCADE)");
    OcctSignalGuard signalGuard;
    // A signal inside OCCT (a segfault on a malformed file) returns to OCC_CATCH_SIGNALS by
    // longjmp and is thrown from there, which skips the destructors of everything constructed
    // after it: what owns memory of ours lives outside (fuzz_step found the file name leaking).
    const QByteArray name = QFile::encodeName(path);
    std::unique_ptr<XSControl_Reader> reader;
    TopoDS_Shape shape;
    try {
        OCC_CATCH_SIGNALS
        if (iges)
            reader = std::make_unique<IGESControl_Reader>();
        else
            reader = std::make_unique<STEPControl_Reader>();
        // Shapes come out in this unit, whatever the file's own (STEP and IGES both carry one).
        Interface_Static::SetCVal("xstep.cascade.unit", "MM");
        if (reader->ReadFile(name.constData()) != IFSelect_RetDone)
            return fail(QStringLiteral("not a readable %1 file")
                            .arg(iges ? QStringLiteral("IGES") : QStringLiteral("STEP")));
        reader->TransferRoots();
        shape = reader->OneShape();
        if (shape.IsNull())
            return fail(QStringLiteral("the file holds no shape"));
        for (TopExp_Explorer ex(shape, TopAbs_SOLID); ex.More(); ex.Next())
            ++result.solids;

        Bnd_Box box;
        BRepBndLib::Add(shape, box);
        if (box.IsVoid())
            return fail(QStringLiteral("the file holds no surfaces"));
        const double diagonal = std::sqrt(box.SquareExtent());
        // IGES (and a STEP file of loose faces) has no shared edges between its faces: sew them,
        // so the faces' tessellations meet on common edges and a closed body is a closed mesh.
        if (iges || result.solids == 0) {
            BRepBuilderAPI_Sewing sewing(std::clamp(1e-5 * diagonal, 1e-4, 0.1));
            sewing.Add(shape);
            sewing.Perform();
            if (!sewing.SewedShape().IsNull())
                shape = sewing.SewedShape();
        }
        double chord = chordToleranceMm;
        if (!(chord > 0.0) || !std::isfinite(chord))
            chord = std::clamp(2e-4 * diagonal, 0.001, 0.2);
        result.chordToleranceMm = chord;
        BRepMesh_IncrementalMesh mesher(shape, chord, Standard_False, 0.2, Standard_False);
        if (!mesher.IsDone())
            return fail(QStringLiteral("OpenCASCADE could not tessellate the shape"));

        sweep::TriangleMesh& out = result.mesh;
        std::size_t untessellated = 0;
        for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next()) {
            const TopoDS_Face& face = TopoDS::Face(ex.Current());
            TopLoc_Location location;
            const Handle(Poly_Triangulation) triangulation =
                BRep_Tool::Triangulation(face, location);
            if (triangulation.IsNull() || triangulation->NbTriangles() == 0) {
                ++untessellated;
                continue;
            }
            ++result.faces;
            if (out.triangleCount() + std::uint64_t(triangulation->NbTriangles()) > maxTriangles)
                return fail(QStringLiteral("the tessellation has more than %1 triangles: give a "
                                           "coarser chord tolerance")
                                .arg(maxTriangles));
            const auto base = static_cast<std::uint32_t>(out.vertexCount());
            const gp_Trsf transform = location.Transformation();
            for (int i = 1; i <= triangulation->NbNodes(); ++i) {
                gp_Pnt p = triangulation->Node(i);
                if (!location.IsIdentity())
                    p.Transform(transform);
                out.positions.push_back(static_cast<float>(p.X()));
                out.positions.push_back(static_cast<float>(p.Y()));
                out.positions.push_back(static_cast<float>(p.Z()));
                out.uv.push_back(0.0f);
                out.uv.push_back(0.0f);
            }
            const bool reversed = face.Orientation() == TopAbs_REVERSED;
            for (int t = 1; t <= triangulation->NbTriangles(); ++t) {
                int a = 0, b = 0, c = 0;
                triangulation->Triangle(t).Get(a, b, c);
                if (reversed)
                    std::swap(b, c);
                for (int corner : {a, b, c}) {
                    if (corner < 1 || corner > triangulation->NbNodes())
                        return fail(QStringLiteral("OpenCASCADE gave a bad triangulation"));
                    out.indices.push_back(base + static_cast<std::uint32_t>(corner - 1));
                }
            }
        }
        if (untessellated > 0)
            result.warnings
                << QStringLiteral("%1 faces could not be tessellated").arg(untessellated);
        if (out.triangleCount() == 0)
            return fail(QStringLiteral("the file holds no faces that tessellate"));
        out.normals = sweep::vertexNormals(out);
    } catch (const Standard_Failure& failure) {
        return fail(QStringLiteral("OpenCASCADE failed to read it: %1")
                        .arg(QString::fromLocal8Bit(failure.GetMessageString()).simplified()));
    }
    return result;
}

} // namespace interchange::detail
