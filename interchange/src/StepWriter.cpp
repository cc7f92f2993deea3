// StepWriter: hoops as exact OpenCASCADE solids, strings as wires, written as STEP AP214 with
// names and colours (XCAF). The only translation unit besides StepReader.cpp that includes OCCT
// (its headers compile slowly). See StepWriter.h.
#include "StepWriter.h"

#include "ExportTarget.h"
#include "StepReader.h"

#include <sweep/Profiles.h>
#include <sweep/SweepMesh.h>

#include <BRepAlgoAPI_Cut.hxx>
#include <BRepBuilderAPI_GTransform.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepBuilderAPI_MakeSolid.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepLib.hxx>
#include <BRepOffsetAPI_ThruSections.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRep_Builder.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <Interface_Static.hxx>
#include <Quantity_Color.hxx>
#include <STEPCAFControl_Writer.hxx>
#include <Standard_Failure.hxx>
#include <TCollection_ExtendedString.hxx>
#include <TDF_Label.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Solid.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_ColorTool.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <gp_Ax2.hxx>
#include <gp_Circ.hxx>
#include <gp_Elips.hxx>
#include <gp_GTrsf.hxx>
#include <gp_Mat.hxx>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <system_error>
#include <vector>

namespace interchange {

namespace {

using Vec3 = Eigen::Vector3d;

struct StepFailure {
    QString message;
};

gp_Pnt pnt(const Vec3& p) {
    return gp_Pnt(p.x(), p.y(), p.z());
}
gp_Dir dir(const Vec3& v) {
    return gp_Dir(v.x(), v.y(), v.z());
}

QString partName(const QString& name, const char* kind, quint64 id) {
    const QString trimmed = name.trimmed();
    return trimmed.isEmpty() ? QStringLiteral("%1_%2").arg(QLatin1String(kind)).arg(id) : trimmed;
}

/// One section of the loft, in world coordinates: where the profile sits and how it is drawn.
struct Section {
    Vec3 origin, tangent, normal, binormal; // the swept frame (twist applied)
    double scale = 1.0;
    Eigen::Matrix3d miter = Eigen::Matrix3d::Identity(); // sharp-corner stretch in the ring plane
};

/// The exact profile outline at a section: one circle or ellipse edge (stretched into a B-spline
/// at a miter), or the polygon.
TopoDS_Wire sectionWire(const Section& s, const model::Hoop& hoop, const sweep::Profile& profile) {
    const sweep::ProfileSpec& spec = hoop.shape.profile;
    const bool mitered = !s.miter.isIdentity(1e-12);
    if (!profile.round()) {
        BRepBuilderAPI_MakePolygon polygon;
        for (const sweep::Vec2& q : profile.points())
            polygon.Add(
                pnt(s.origin + s.miter * (s.scale * (q.x() * s.normal + q.y() * s.binormal))));
        polygon.Close();
        if (!polygon.IsDone())
            throw StepFailure{
                QStringLiteral("the profile of '%1' gives no outline").arg(hoop.name)};
        return polygon.Wire();
    }
    const double a = 0.5 * spec.width * s.scale;
    const double b =
        0.5 * (spec.kind == sweep::ProfileSpec::Kind::Circle ? spec.width : spec.height) * s.scale;
    TopoDS_Edge edge;
    if (std::abs(a - b) <= 1e-12 * std::max(a, b)) {
        edge = BRepBuilderAPI_MakeEdge(
            gp_Circ(gp_Ax2(pnt(s.origin), dir(s.tangent), dir(s.normal)), a));
    } else if (a >= b) {
        edge = BRepBuilderAPI_MakeEdge(
            gp_Elips(gp_Ax2(pnt(s.origin), dir(s.tangent), dir(s.normal)), a, b));
    } else {
        // gp_Elips wants the major axis first: along the binormal, starting at angle 0 = normal.
        const gp_Elips ellipse(gp_Ax2(pnt(s.origin), dir(s.tangent), dir(s.binormal)), b, a);
        edge = BRepBuilderAPI_MakeEdge(ellipse, -0.5 * std::numbers::pi, 1.5 * std::numbers::pi);
    }
    TopoDS_Wire wire = BRepBuilderAPI_MakeWire(edge);
    if (!mitered)
        return wire;
    gp_GTrsf stretch;
    gp_Mat m;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            m.SetValue(r + 1, c + 1, s.miter(r, c));
    stretch.SetVectorialPart(m);
    const Vec3 fixed = s.origin - s.miter * s.origin;
    stretch.SetTranslationPart(gp_XYZ(fixed.x(), fixed.y(), fixed.z()));
    BRepBuilderAPI_GTransform transform(wire, stretch, Standard_True);
    return TopoDS::Wire(transform.Shape());
}

/// The sections of a swept hoop (hoop-local), one per centreline sample, from sweep/'s frames:
/// the twist and scale at each sample's arc length, and the miter the mesh ring has there.
std::vector<Section> hoopSections(const sweep::HoopSolid& solid, const model::Hoop& hoop,
                                  const sweep::Profile& profile) {
    const std::vector<sweep::Frame>& frames = solid.frames();
    const sweep::TriangleMesh& mesh = solid.mesh();
    const std::size_t n = frames.size(), m = profile.size();
    const sweep::ProfileSpec& spec = hoop.shape.profile;
    const double length = solid.length();
    // Arc length of each sample: the mesh keeps it as u of the ring's vertices.
    std::vector<double> arc(n, 0.0);
    const bool haveUv = mesh.uv.size() >= 2 * n * m && mesh.positions.size() >= 3 * n * m;
    for (std::size_t i = 1; i < n; ++i)
        arc[i] = haveUv ? double(mesh.uv[2 * i * m])
                        : arc[i - 1] + (frames[i].origin - frames[i - 1].origin).norm();
    std::vector<Section> sections(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double f = length > 0.0 ? arc[i] / length : 0.0;
        const double twist = (spec.twistStartDeg + (spec.twistEndDeg - spec.twistStartDeg) * f) *
                             std::numbers::pi / 180.0;
        const sweep::Frame& fr = frames[i];
        Section& s = sections[i];
        s.origin = fr.origin;
        s.tangent = fr.tangent;
        s.normal = std::cos(twist) * fr.normal + std::sin(twist) * fr.binormal;
        s.binormal = std::cos(twist) * fr.binormal - std::sin(twist) * fr.normal;
        s.scale = spec.scaleStart + (spec.scaleEnd - spec.scaleStart) * f;
        if (!haveUv)
            continue;
        // A sharp corner: the mesh ring is stretched along a direction d of the ring plane,
        // P = o + (I + (k - 1) d d^T) q. Read d and k off the vertex that moved the most.
        double worst = 0.0;
        std::size_t at = 0;
        Vec3 worstDelta = Vec3::Zero(), worstQ = Vec3::Zero();
        for (std::size_t j = 0; j < m; ++j) {
            const float* p = &mesh.positions[3 * (i * m + j)];
            const sweep::Vec2& q2 = profile.points()[j];
            const Vec3 q = s.scale * (q2.x() * s.normal + q2.y() * s.binormal);
            const Vec3 delta = Vec3(p[0], p[1], p[2]) - (s.origin + q);
            if (delta.norm() > worst) {
                worst = delta.norm();
                at = j;
                worstDelta = delta;
                worstQ = q;
            }
        }
        (void)at;
        const double tolerance = 1e-4 * (1.0 + s.scale * profile.maxRadius());
        if (worst > tolerance) {
            Vec3 d = worstDelta - worstDelta.dot(s.tangent) * s.tangent;
            if (d.norm() < 1e-12)
                continue;
            d.normalize();
            const double along = std::abs(d.dot(worstQ));
            if (along < 1e-9)
                continue;
            const double k = 1.0 + worstDelta.norm() / along;
            s.miter = Eigen::Matrix3d::Identity() + (k - 1.0) * d * d.transpose();
        }
    }
    return sections;
}

/// A swept hoop as one solid in world coordinates.
TopoDS_Shape sweptSolid(const sweep::HoopSolid& solid, const model::Hoop& hoop,
                        const Eigen::Isometry3d& pose) {
    const sweep::Profile profile = sweep::Profile::fromSpec(hoop.shape.profile);
    std::vector<Section> sections = hoopSections(solid, hoop, profile);
    if (sections.size() < 2)
        throw StepFailure{QStringLiteral("'%1' has too few centreline samples").arg(hoop.name)};
    const Eigen::Matrix3d R = pose.linear();
    auto toWorld = [&](Section& s) {
        s.origin = pose * s.origin;
        s.tangent = R * s.tangent;
        s.normal = R * s.normal;
        s.binormal = R * s.binormal;
        s.miter = R * s.miter * R.transpose();
    };
    for (Section& s : sections)
        toWorld(s);

    BRepOffsetAPI_ThruSections loft(Standard_True, Standard_True, 1e-6);
    loft.CheckCompatibility(Standard_False);
    const bool closed = solid.closed();
    const bool domes = !closed && hoop.shape.sweep.caps == sweep::CapStyle::Round;
    // Round caps: the mesh's dome rings (the profile shrunk towards a tip), lofted the same way.
    const int rings = sweep::roundCapRings(profile.size());
    auto dome = [&](const Section& rim, bool end) {
        std::vector<TopoDS_Wire> wires;
        const Vec3 e = end ? rim.tangent : Vec3(-rim.tangent);
        const double h = rim.scale * profile.capHeight();
        for (int k = 1; k <= rings; ++k) {
            const double phi = 0.5 * std::numbers::pi * k / (rings + 1);
            Section ring = rim;
            ring.origin = rim.origin + h * std::sin(phi) * e;
            ring.scale = rim.scale * std::cos(phi);
            ring.miter = Eigen::Matrix3d::Identity();
            wires.push_back(sectionWire(ring, hoop, profile));
        }
        return std::make_pair(wires, BRepBuilderAPI_MakeVertex(pnt(rim.origin + h * e)).Vertex());
    };
    if (domes) {
        auto [wires, tip] = dome(sections.front(), false);
        loft.AddVertex(tip);
        for (auto it = wires.rbegin(); it != wires.rend(); ++it)
            loft.AddWire(*it);
    }
    std::vector<TopoDS_Wire> wires;
    wires.reserve(sections.size());
    for (const Section& s : sections)
        wires.push_back(sectionWire(s, hoop, profile));
    for (const TopoDS_Wire& w : wires)
        loft.AddWire(w);
    if (closed)
        loft.AddWire(wires.front()); // the same wire first and last: the loft closes on itself
    if (domes) {
        auto [endWires, tip] = dome(sections.back(), true);
        for (const TopoDS_Wire& w : endWires)
            loft.AddWire(w);
        loft.AddVertex(tip);
    }
    loft.Build();
    if (!loft.IsDone())
        throw StepFailure{
            QStringLiteral("OpenCASCADE could not loft the solid of '%1'").arg(hoop.name)};
    TopoDS_Shape shape = loft.Shape();
    for (TopExp_Explorer ex(shape, TopAbs_SOLID); ex.More(); ex.Next()) {
        TopoDS_Solid s = TopoDS::Solid(ex.Current());
        BRepLib::OrientClosedSolid(s);
        return s;
    }
    throw StepFailure{QStringLiteral("the loft of '%1' is not a solid").arg(hoop.name)};
}

/// An imported mesh part as a faceted solid (one planar face per triangle, sewn).
TopoDS_Shape facetedSolid(const sweep::TriangleMesh& mesh, const Eigen::Isometry3d& pose,
                          const QString& name) {
    constexpr std::size_t kMaxTriangles = 50000;
    if (mesh.triangleCount() > kMaxTriangles)
        throw StepFailure{QStringLiteral("mesh part '%1' has %2 triangles: STEP export takes at "
                                         "most %3 per mesh part")
                              .arg(name)
                              .arg(mesh.triangleCount())
                              .arg(kMaxTriangles)};
    Eigen::AlignedBox3d box;
    std::vector<Vec3> points(mesh.vertexCount());
    for (std::size_t v = 0; v < points.size(); ++v) {
        points[v] = pose * Vec3(mesh.positions[3 * v], mesh.positions[3 * v + 1],
                                mesh.positions[3 * v + 2]);
        box.extend(points[v]);
    }
    const double tolerance = std::max(1e-6, 1e-6 * box.diagonal().norm());
    BRepBuilderAPI_Sewing sewing(tolerance);
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        const Vec3& a = points[mesh.indices[3 * t]];
        const Vec3& b = points[mesh.indices[3 * t + 1]];
        const Vec3& c = points[mesh.indices[3 * t + 2]];
        if ((b - a).cross(c - a).norm() <= tolerance * tolerance)
            continue;
        BRepBuilderAPI_MakePolygon triangle(pnt(a), pnt(b), pnt(c), Standard_True);
        BRepBuilderAPI_MakeFace face(triangle.Wire(), Standard_True);
        if (face.IsDone())
            sewing.Add(face.Face());
    }
    sewing.Perform();
    BRepBuilderAPI_MakeSolid solid;
    int shells = 0;
    for (TopExp_Explorer ex(sewing.SewedShape(), TopAbs_SHELL); ex.More(); ex.Next(), ++shells)
        solid.Add(TopoDS::Shell(ex.Current()));
    if (shells == 0 || !solid.IsDone())
        throw StepFailure{QStringLiteral("mesh part '%1' does not sew into a solid").arg(name)};
    TopoDS_Solid result = solid.Solid();
    BRepLib::OrientClosedSolid(result);
    return result;
}

/// Through holes at every anchor of the hoop's sectors: a cylinder of the hole diameter along the
/// surface normal, from just outside the anchor through the whole profile.
TopoDS_Shape drillHoles(const TopoDS_Shape& body, const model::Document& document,
                        const model::Hoop& hoop, const sweep::HoopSolid& solid,
                        const ExportOptions& options, const Eigen::Isometry3d& pose) {
    if (solid.isMesh() || solid.centreline().empty())
        return body;
    const sweep::Profile profile = sweep::Profile::fromSpec(hoop.shape.profile);
    TopTools_ListOfShape tools;
    const double length = solid.length();
    for (model::SectorId sid : document.sectorsOf(hoop.id)) {
        const model::Sector* sector = document.sector(sid);
        if (!sector)
            continue;
        const double diameter = options.holeDiameterMm > 0.0 ? options.holeDiameterMm
                                                             : sectorHoleDiameterMm(document, sid);
        double span = sector->end - sector->start;
        if (span <= 0.0)
            span += 1.0; // the rule of Document::localAnchorPoints
        const int n = std::max(0, sector->anchorCount);
        const double side = sector->sideDeg * std::numbers::pi / 180.0;
        for (int i = 0; i < n; ++i) {
            const int cell = sector->direction == model::SectorDirection::Forward ? i : n - 1 - i;
            double t = sector->start + (cell + 0.5) / n * span;
            if (solid.closed())
                t -= std::floor(t);
            const sweep::SurfacePoint at = solid.evaluate(t * length, side);
            const Vec3 p = pose * at.position;
            const Vec3 normal = (pose.linear() * at.normal).normalized();
            const double margin = 1.0 + diameter;
            const double depth = 2.0 * profile.maxRadius() * solid.scaleAt(t * length) * 1.5;
            tools.Append(BRepPrimAPI_MakeCylinder(gp_Ax2(pnt(p + margin * normal), dir(-normal)),
                                                  0.5 * diameter, margin + depth)
                             .Shape());
        }
    }
    if (tools.IsEmpty())
        return body;
    TopTools_ListOfShape arguments;
    arguments.Append(body);
    BRepAlgoAPI_Cut cut;
    cut.SetArguments(arguments);
    cut.SetTools(tools);
    cut.SetRunParallel(Standard_False);
    cut.Build();
    if (!cut.IsDone() || cut.HasErrors())
        throw StepFailure{
            QStringLiteral("OpenCASCADE could not drill the holes of '%1'").arg(hoop.name)};
    for (TopExp_Explorer ex(cut.Shape(), TopAbs_SOLID); ex.More(); ex.Next())
        return ex.Current();
    throw StepFailure{QStringLiteral("drilling the holes of '%1' left no solid").arg(hoop.name)};
}

/// Strings between two world points: a wire edge, or a solid cylinder of the given diameter.
void addString(BRep_Builder& builder, TopoDS_Compound& compound, const Vec3& a, const Vec3& b,
               StringsAs as, double diameter, int* count) {
    const Vec3 d = b - a;
    if (d.norm() < 1e-9)
        return;
    if (as == StringsAs::Tubes)
        builder.Add(compound, BRepPrimAPI_MakeCylinder(gp_Ax2(pnt(a), dir(d.normalized())),
                                                       0.5 * diameter, d.norm())
                                  .Shape());
    else
        builder.Add(compound, BRepBuilderAPI_MakeEdge(pnt(a), pnt(b)).Edge());
    ++*count;
}

class XcafDocument {
public:
    XcafDocument() {
        app_ = XCAFApp_Application::GetApplication();
        app_->NewDocument(TCollection_ExtendedString("MDTV-XCAF"), doc_);
        shapes_ = XCAFDoc_DocumentTool::ShapeTool(doc_->Main());
        colours_ = XCAFDoc_DocumentTool::ColorTool(doc_->Main());
    }
    ~XcafDocument() {
        if (!doc_.IsNull() && doc_->IsOpened())
            app_->Close(doc_);
    }
    XcafDocument(const XcafDocument&) = delete;
    XcafDocument& operator=(const XcafDocument&) = delete;

    void add(const TopoDS_Shape& shape, const QString& name, const QColor& colour) {
        const TDF_Label label = shapes_->AddShape(shape, Standard_False);
        const QByteArray utf8 = name.toUtf8();
        TDataStd_Name::Set(label, TCollection_ExtendedString(utf8.constData(), Standard_True));
        const Quantity_Color c(colour.redF(), colour.greenF(), colour.blueF(), Quantity_TOC_sRGB);
        colours_->SetColor(label, c, XCAFDoc_ColorGen);
        colours_->SetColor(label, c, XCAFDoc_ColorSurf);
        colours_->SetColor(label, c, XCAFDoc_ColorCurv);
    }
    const Handle(TDocStd_Document) & document() const { return doc_; }

private:
    Handle(XCAFApp_Application) app_;
    Handle(TDocStd_Document) doc_;
    Handle(XCAFDoc_ShapeTool) shapes_;
    Handle(XCAFDoc_ColorTool) colours_;
};

} // namespace

double sectorHoleDiameterMm(const model::Document& document, model::SectorId sector) {
    double thickest = 0.0;
    for (model::StringingId id : document.stringingsOf(sector))
        if (const model::Stringing* s = document.stringing(id))
            thickest = std::max(thickest, s->material.diameterMm);
    return thickest > 0.0 ? thickest + 0.5 : 1.0;
}

bool writeStep(const model::Document& document, const ExportOptions& options, const QString& path,
               QString* error) {
    auto fail = [&](const QString& message) {
        if (error)
            *error = message.simplified();
        return false;
    };
    const QFileInfo target(path);
    const QDir folder = target.absoluteDir();
    if (const QString problem = detail::targetProblem(path); !problem.isEmpty())
        return fail(problem);
    const std::vector<model::Hoop>& hoops = document.hoops();
    const bool anyStrings = options.strings != StringsAs::None &&
                            (document.stringCount() > 0 || !document.hooks().empty());
    if (hoops.empty() && !anyStrings)
        return fail(QStringLiteral("nothing to export: the sculpture has no hoops%1")
                        .arg(options.strings == StringsAs::None
                                 ? QString()
                                 : QStringLiteral(", strings or hooks")));
    // Work units: one per hoop, one for the strings, one for writing the file.
    const double total = double(hoops.size()) + 2.0;
    auto report = [&](double done) { return !options.progress || options.progress(done / total); };
    if (!report(0.0))
        return fail(QStringLiteral("cancelled"));
    detail::quietOpenCascade();
    try {
        XcafDocument xcaf;
        for (std::size_t h = 0; h < hoops.size(); ++h) {
            const model::Hoop& hoop = hoops[h];
            const QString name = partName(hoop.name, "hoop", hoop.id.value);
            const sweep::HoopSolid& solid = document.solid(hoop.id);
            const Eigen::Isometry3d pose = document.hoopTransform(hoop.id);
            TopoDS_Shape shape = solid.isMesh() ? facetedSolid(solid.mesh(), pose, name)
                                                : sweptSolid(solid, hoop, pose);
            if (options.holes)
                shape = drillHoles(shape, document, hoop, solid, options, pose);
            xcaf.add(shape, name, hoop.colour);
            if (!report(double(h) + 1.0))
                return fail(QStringLiteral("cancelled"));
        }
        if (options.strings != StringsAs::None) {
            BRep_Builder builder;
            for (const model::Stringing& stringing : document.stringings()) {
                TopoDS_Compound compound;
                builder.MakeCompound(compound);
                int count = 0;
                for (const model::StringSegment& s : document.strings(stringing.id))
                    addString(builder, compound, s.a, s.b, options.strings,
                              stringing.material.diameterMm, &count);
                if (count > 0)
                    xcaf.add(compound, partName(stringing.name, "stringing", stringing.id.value),
                             stringing.colour);
            }
            TopoDS_Compound hooks;
            builder.MakeCompound(hooks);
            int count = 0;
            for (const model::Hook& hook : document.hooks())
                if (hook.kind == model::HookKind::Rope)
                    addString(builder, hooks, hook.position, document.hookAttachmentPoint(hook.id),
                              options.strings, options.tubes.hookStringDiameterMm, &count);
            if (count > 0)
                xcaf.add(hooks, QStringLiteral("hook_strings"),
                         QColor::fromRgbF(0.35f, 0.2f, 0.1f));
        }
        if (!report(double(hoops.size()) + 1.0))
            return fail(QStringLiteral("cancelled"));

        QTemporaryDir staging(folder.filePath(QStringLiteral(".stringsculpt-export-XXXXXX")));
        if (!staging.isValid())
            return fail(QStringLiteral("cannot write to folder '%1': %2")
                            .arg(folder.path(), staging.errorString()));
        const QString staged = staging.filePath(QStringLiteral("export.step"));
        STEPCAFControl_Writer writer;
        Interface_Static::SetCVal("write.step.schema", "AP214IS");
        Interface_Static::SetCVal("write.step.unit", "MM");
        Interface_Static::SetCVal("write.step.product.name", "StringSculpt");
        writer.SetNameMode(Standard_True);
        writer.SetColorMode(Standard_True);
        if (!writer.Transfer(xcaf.document(), STEPControl_AsIs))
            return fail(QStringLiteral("cannot export '%1': OpenCASCADE could not translate the "
                                       "shapes to STEP")
                            .arg(path));
        if (writer.Write(QFile::encodeName(staged).constData()) != IFSelect_RetDone ||
            !QFileInfo::exists(staged))
            return fail(QStringLiteral("cannot export '%1': OpenCASCADE could not write the file")
                            .arg(path));
        if (!report(total))
            return fail(QStringLiteral("cancelled")); // the staging folder goes with its file
        if (const QString problem = detail::moveIntoPlace(staged, target.absoluteFilePath());
            !problem.isEmpty())
            return fail(problem);
    } catch (const StepFailure& failure) {
        return fail(QStringLiteral("cannot export '%1': %2").arg(path, failure.message));
    } catch (const Standard_Failure& failure) {
        return fail(QStringLiteral("cannot export '%1': OpenCASCADE failed: %2")
                        .arg(path, QString::fromLocal8Bit(failure.GetMessageString())));
    } catch (const std::exception& e) {
        return fail(
            QStringLiteral("cannot export '%1': %2").arg(path, QString::fromLocal8Bit(e.what())));
    }
    return true;
}

} // namespace interchange
