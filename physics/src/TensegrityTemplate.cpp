// TensegrityTemplate.cpp — the n-strut prism: struts B_i–T_i (bottom node i at angle 360°·i/n, top
// node i at that angle plus the twist), bottom strings B_i–B_i+1, top strings T_i–T_i+1 and side
// strings B_i–T_i−1; built through the model's commands, then form-found and put on the ground (or
// hung from one hook above each top node).
#include "physics/TensegrityTemplate.h"

#include "physics/DocumentPhysics.h"
#include "physics/StaticAnalysis.h"

#include <model/Document.h>
#include <model/commands/HookCommands.h>
#include <model/commands/HoopCommands.h>
#include <model/commands/SectorCommands.h>
#include <model/commands/StringingCommands.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace physics {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
using model::Vec3;

template <class Command, class... Args>
Command* push(model::Document& d, QStringList& problems, Args&&... args) {
    auto* command = new Command(d, std::forward<Args>(args)...);
    if (!command->problems().isEmpty()) {
        problems << command->problems();
        delete command;
        return nullptr;
    }
    d.undoStack().push(command);
    return command;
}

// The side angle (degrees) of the hole at arc length s whose surface normal points along the
// world direction as nearly as the profile allows: v = atan2(d·binormal, d·normal) in the swept
// frame.
double sideFacing(const model::Document& d, model::HoopId hoop, double s, const Vec3& direction) {
    const Vec3 local = d.hoopTransform(hoop).linear().transpose() * direction;
    const sweep::Frame frame = d.solid(hoop).sweptFrameAt(s);
    return std::atan2(local.dot(frame.binormal), local.dot(frame.normal)) / kDeg;
}

// Lowest point (mm) of the document's collision capsules.
double lowestPoint(const model::Document& d) {
    const Scene scene = sceneFromDocument(d);
    double lowest = std::numeric_limits<double>::infinity();
    for (const Body& b : scene.bodies)
        for (const Capsule& c : b.collision)
            lowest = std::min({lowest, c.a.z() - c.radius, c.b.z() - c.radius});
    return lowest / kMetresPerMm;
}

// Moves the parts to the elastic equilibrium under gravity and gives every string (one a stringing
// here) and hook the tension it has there as its pretension: the rest lengths stay as they are
// (L'/(1 + T'/EA) = L0), so the design is then exactly the pose it hangs in.
bool settleUnderGravity(model::Document& d, QString* problem) {
    AdapterMap map;
    const Scene scene = sceneFromDocument(d, {}, &map);
    const StaticAnalysis a = analyse(scene);
    if (!a.elastic.solved || !a.elastic.converged) {
        *problem = QStringLiteral("the prism finds no balance under its weight");
        return false;
    }
    for (size_t i = 0; i < map.bodies.size(); ++i)
        d.undoStack().push(
            new model::MoveHoopCommand(d, map.bodies[i],
                                       model::Pose::fromIsometry(currentHoopTransform(
                                           map.designTransforms[i], a.bodies[i].pose)),
                                       0));
    for (size_t j = 0; j < map.cables.size(); ++j) {
        const CableSource& src = map.cables[j];
        const double tension = a.cables[j].elasticTension;
        if (src.kind == CableSource::Kind::String) {
            const model::Stringing* s = d.stringing(src.stringing);
            if (!s || d.strings(src.stringing).size() != 1)
                continue;
            model::StringMaterial m = s->material;
            m.pretensionN = tension;
            d.undoStack().push(new model::EditStringMaterialCommand(d, src.stringing, m));
        } else if (const model::Hook* hook = d.hook(src.hook);
                   hook && hook->kind == model::HookKind::Rope) {
            model::Hook h = *hook;
            h.lengthMm = (d.hookAttachmentPoint(h.id) - h.position).norm();
            h.pretensionN = tension;
            d.undoStack().push(new model::EditHookCommand(d, h));
        }
    }
    return true;
}

} // namespace

double selfStressedTwistDeg(int struts) {
    return 90.0 + 180.0 / std::max(struts, 1);
}

QString checkPrismOptions(const PrismOptions& o) {
    if (o.struts < 3 || o.struts > 12)
        return QStringLiteral("A prism has 3 to 12 struts (asked %1).").arg(o.struts);
    if (!(o.radiusMm >= 10.0 && o.radiusMm <= 5000.0))
        return QStringLiteral("The radius must be 10 to 5,000 mm.");
    if (!(o.heightMm >= 10.0 && o.heightMm <= 10000.0))
        return QStringLiteral("The height must be 10 to 10,000 mm.");
    if (!(o.strutDiameterMm > 0.0 && o.strutDiameterMm <= 0.5 * o.radiusMm))
        return QStringLiteral("The strut diameter must be above 0 and at most half the radius.");
    if (!(o.pretensionN > 0.0 && o.pretensionN <= 0.5 * o.breakingLoadN))
        return QStringLiteral("The pretension must be above 0 N and at most half the strings' "
                              "breaking load (%1 N).")
            .arg(o.breakingLoadN);
    if (!(o.twistDeg == 0.0 || (o.twistDeg > 0.0 && o.twistDeg < 180.0)))
        return QStringLiteral("The twist must be between 0° and 180°.");
    if (!(o.holeOffsetMm > 0.0))
        return QStringLiteral("The holes must sit inside the struts (offset above 0 mm).");
    return {};
}

PrismResult makeTensegrityPrism(const PrismOptions& o) {
    PrismResult result;
    result.message = checkPrismOptions(o);
    if (!result.message.isEmpty())
        return result;
    const int n = o.struts;
    const double twist = (o.twistDeg > 0.0 ? o.twistDeg : selfStressedTwistDeg(n)) * kDeg;
    const double baseZ = o.standing ? o.strutDiameterMm : o.heightMm + 2.0 * o.hookLengthMm;
    model::Document d;
    QStringList problems;
    std::vector<model::HoopId> struts;
    std::vector<model::SectorId> bottom, top;
    auto bottomNode = [&](int i) {
        const double a = 2.0 * std::numbers::pi * ((i + n) % n) / n;
        return Vec3(o.radiusMm * std::cos(a), o.radiusMm * std::sin(a), baseZ);
    };
    auto topNode = [&](int i) {
        const double a = 2.0 * std::numbers::pi * ((i + n) % n) / n + twist;
        return Vec3(o.radiusMm * std::cos(a), o.radiusMm * std::sin(a), baseZ + o.heightMm);
    };
    for (int i = 0; i < n; ++i) {
        const Vec3 b = bottomNode(i), t = topNode(i);
        // The strings at each end pull along the sum of their directions: the hole is drilled on
        // that side, so that a turn of the strut about its axis is resisted (like a hanging weight)
        // instead of driven (like a weight balanced on top).
        const Vec3 pullBottom = (bottomNode(i + 1) - b).normalized() +
                                (bottomNode(i - 1) - b).normalized() +
                                (topNode(i - 1) - b).normalized();
        const Vec3 pullTop = (topNode(i + 1) - t).normalized() + (topNode(i - 1) - t).normalized() +
                             (bottomNode(i + 1) - t).normalized();
        const double length = (t - b).norm();
        model::Hoop strut;
        strut.name = QStringLiteral("Strut %1").arg(i + 1);
        strut.shape.curve.kind = sweep::CurveSpec::Kind::LineSegment;
        strut.shape.curve.width = length;
        strut.shape.profile.width = strut.shape.profile.height = o.strutDiameterMm;
        strut.shape.profile.segments = 16;
        strut.pose.position = (b + t) / 2.0;
        strut.pose.rotation =
            Eigen::Quaterniond::FromTwoVectors(Vec3::UnitX(), (t - b).normalized());
        strut.colour = QColor(0x8d, 0x55, 0x24);
        strut.densityGPerCm3 = o.strutDensityGPerCm3;
        auto* add = push<model::AddHoopCommand>(d, problems, strut);
        if (!add)
            break;
        const model::HoopId id = add->hoopId();
        struts.push_back(id);
        // One hole at each end, holeOffset from it, on the side its strings pull towards.
        const double e = std::min(0.25, 2.0 * o.holeOffsetMm / length);
        for (const bool atTop : {false, true}) {
            model::Sector s;
            s.hoop = id;
            s.name = atTop ? QStringLiteral("Top end") : QStringLiteral("Bottom end");
            s.anchorCount = 1;
            s.start = atTop ? 1.0 - e : 0.0;
            s.end = atTop ? 1.0 : e;
            // Hanging, the top hole also takes the hook: it faces up, towards the hook, so that
            // the hook holds the strut's turn about its axis like a weight hanging from it.
            const Vec3 pull = atTop ? pullTop : (o.standing ? pullBottom : Vec3::UnitZ());
            s.sideDeg =
                sideFacing(d, id, (atTop ? 1.0 - e / 2.0 : e / 2.0) * d.solid(id).length(), pull);
            auto* sector = push<model::AddSectorCommand>(d, problems, s);
            if (!sector)
                break;
            (atTop ? top : bottom).push_back(sector->sectorId());
        }
    }
    auto string = [&](model::SectorId from, model::SectorId to, const QString& name,
                      const QColor& colour) {
        model::Stringing s;
        s.name = name;
        s.from = from;
        s.to = to;
        s.colour = colour;
        s.material.diameterMm = o.stringDiameterMm;
        s.material.stiffnessEaN = o.stringEaN;
        s.material.breakingLoadN = o.breakingLoadN;
        s.material.pretensionN = o.pretensionN;
        push<model::AddStringingCommand>(d, problems, s);
    };
    if (problems.isEmpty() && static_cast<int>(top.size()) == n &&
        static_cast<int>(bottom.size()) == n) {
        for (int i = 0; i < n; ++i) {
            string(bottom[i], bottom[(i + 1) % n], QStringLiteral("Bottom %1").arg(i + 1),
                   QColor(0x1d, 0x35, 0x57));
            string(top[i], top[(i + 1) % n], QStringLiteral("Top %1").arg(i + 1),
                   QColor(0x1d, 0x35, 0x57));
            string(bottom[i], top[(i + n - 1) % n], QStringLiteral("Side %1").arg(i + 1),
                   QColor(0xe7, 0x6f, 0x51));
        }
    }
    if (!problems.isEmpty()) {
        result.message = QStringLiteral("The prism could not be built: %1").arg(problems.first());
        return result;
    }
    if (o.standing) {
        // Put the lowest point of the struts on the ground (0.01 mm above it: within the contact
        // distance).
        Eigen::Isometry3d lift = Eigen::Isometry3d::Identity();
        lift.translation() = Vec3(0, 0, d.scene().groundHeightMm + 0.01 - lowestPoint(d));
        d.undoStack().push(new model::TransformSculptureCommand(d, lift, 0));
    } else {
        for (int i = 0; i < n; ++i) {
            model::Hook h;
            h.name = QStringLiteral("Hook %1").arg(i + 1);
            h.hoop = struts[static_cast<size_t>(i)];
            // Hung by its bottom nodes: the prism then carries its weight in compression, as it
            // does standing (hung by the top nodes, the weight pulls the twist open). The bottom
            // hole faces up, towards its hook.
            h.localPoint = d.localAnchorPoints(bottom[static_cast<size_t>(i)]).front();
            h.position = d.anchorPoints(bottom[static_cast<size_t>(i)]).front() +
                         Vec3(0, 0, o.heightMm + o.hookLengthMm);
            h.lengthMm = o.heightMm + o.hookLengthMm;
            push<model::AddHookCommand>(d, problems, h);
        }
    }
    if (o.formFind) {
        result.form = findForm(d);
        if (!result.form.ok) {
            result.message = result.form.message;
            return result;
        }
        applyForm(d, result.form);
        // The hooks go straight above where their strings are now tied: a slanting hook string
        // would pull the prism sideways and turn it on its strings.
        for (const model::Hook& hook : std::vector<model::Hook>(d.hooks())) {
            model::Hook h = hook;
            h.position = d.hookAttachmentPoint(h.id) + Vec3(0, 0, h.lengthMm);
            d.undoStack().push(new model::EditHookCommand(d, h));
        }
        // Hanging, the weight turns the struts a little on their strings (their holes sit beside
        // the axis): the design is the pose it then hangs in, so that it hangs exactly as drawn.
        if (!o.standing && !settleUnderGravity(d, &result.message))
            return result;
    }
    result.ok = true;
    result.data = d.data();
    result.message = o.formFind ? result.form.message
                                : QStringLiteral("Prism built at a twist of %1° (not form-found)")
                                      .arg(twist / kDeg, 0, 'f', 1);
    return result;
}

} // namespace physics
