// FormFinding.cpp — findForm (see physics/FormFinding.h): a Levenberg–Marquardt iteration with
// minimum-norm steps on the rigid-body wrench balance with positive, grouped tensions, and its
// document adapter (groups = stringings and hook strings; the result re-seated where it stood).
#include "physics/FormFinding.h"

#include "StaticKernels.h"
#include "physics/DocumentPhysics.h"
#include "physics/StaticAnalysis.h"

#include <model/UndoMacro.h>
#include <model/commands/HookCommands.h>
#include <model/commands/HoopCommands.h>
#include <model/commands/StringingCommands.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <unordered_map>

namespace physics {

namespace {

using detail::PoseState;

struct Problem {
    const Scene& scene;
    const TensionGroups& groups;
    double Lc = 1.0;
    double scale = 1.0; // prestress scale T̄, N
    bool gravity = true;
    bool scaleRow = false; // hold the geometric mean of the scaled groups
    int bodies = 0;
    int unknowns() const { return 6 * bodies + static_cast<int>(groups.initialTension.size()); }
    int equations() const { return 6 * bodies + (scaleRow ? 1 : 0); }

    double tension(const Eigen::VectorXd& eta, int cable) const {
        const int g = groups.cableGroup[static_cast<size_t>(cable)];
        return groups.initialTension[static_cast<size_t>(g)] * std::exp(eta[g]);
    }

    Eigen::VectorXd residual(const PoseState& pose, const Eigen::VectorXd& eta) const {
        Eigen::VectorXd r = Eigen::VectorXd::Zero(equations());
        for (size_t j = 0; j < scene.cables.size(); ++j) {
            const Cable& c = scene.cables[j];
            const Eigen::Vector3d pA = pose.point(scene, c.bodyA, c.anchorA);
            const Eigen::Vector3d pB = pose.point(scene, c.bodyB, c.anchorB);
            const Eigen::Vector3d d = pB - pA;
            const double L = d.norm();
            if (!(L > 0.0))
                continue;
            const Eigen::Vector3d f = tension(eta, static_cast<int>(j)) * d / L;
            r.segment<3>(6 * c.bodyA) += f;
            r.segment<3>(6 * c.bodyA + 3) +=
                (pA - pose.com[static_cast<size_t>(c.bodyA)]).cross(f) / Lc;
            if (c.bodyB != kWorld) {
                r.segment<3>(6 * c.bodyB) -= f;
                r.segment<3>(6 * c.bodyB + 3) -=
                    (pB - pose.com[static_cast<size_t>(c.bodyB)]).cross(f) / Lc;
            }
        }
        if (gravity)
            for (int i = 0; i < bodies; ++i)
                r.segment<3>(6 * i) += scene.bodies[static_cast<size_t>(i)].mass * scene.gravity;
        r.head(6 * bodies) /= scale;
        if (scaleRow) {
            double sum = 0.0;
            int count = 0;
            for (size_t g = 0; g < groups.scaled.size(); ++g)
                if (groups.scaled[g]) {
                    sum += eta[static_cast<Eigen::Index>(g)];
                    ++count;
                }
            r[6 * bodies] = count > 0 ? sum / count : 0.0;
        }
        return r;
    }

    // The pose moved by the scaled step dz (translation in Lc, rotation in rad) from `pose`.
    PoseState moved(const PoseState& pose, const Eigen::VectorXd& dz) const {
        PoseState p = pose;
        for (int i = 0; i < bodies; ++i) {
            const auto k = static_cast<size_t>(i);
            p.com[k] += Lc * dz.segment<3>(6 * i);
            p.rotation[k] = detail::rotationFromVector(dz.segment<3>(6 * i + 3)) * p.rotation[k];
        }
        return p;
    }
};

double maxAbs(const Eigen::VectorXd& v) {
    return v.size() ? v.cwiseAbs().maxCoeff() : 0.0;
}

} // namespace

FormFindResult findForm(const Scene& scene, const TensionGroups& groups,
                        const FormFindOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    FormFindResult out;
    auto finish = [&]() {
        out.milliseconds =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        return out;
    };
    const std::vector<std::string> errors = validate(scene);
    if (!errors.empty()) {
        out.problem = "invalid scene: " + errors.front();
        return finish();
    }
    const int G = static_cast<int>(groups.initialTension.size());
    if (groups.cableGroup.size() != scene.cables.size() ||
        groups.scaled.size() != static_cast<size_t>(G)) {
        out.problem = "tension groups do not match the cables";
        return finish();
    }
    for (int g : groups.cableGroup)
        if (g < 0 || g >= G) {
            out.problem = "a cable has no tension group";
            return finish();
        }
    for (double t : groups.initialTension)
        if (!(t > 0.0) || !std::isfinite(t)) {
            out.problem = "every starting tension must be positive";
            return finish();
        }
    if (scene.cables.empty() || scene.bodies.empty()) {
        out.problem = "no strings to find a form with";
        return finish();
    }

    Problem problem{scene, groups};
    problem.bodies = static_cast<int>(scene.bodies.size());
    problem.Lc = characteristicLength(scene);
    problem.gravity = options.gravity && scene.gravity.norm() > 0.0;
    double logSum = 0.0;
    int scaledCount = 0;
    for (int g = 0; g < G; ++g)
        if (groups.scaled[static_cast<size_t>(g)]) {
            logSum += std::log(groups.initialTension[static_cast<size_t>(g)]);
            ++scaledCount;
        }
    problem.scale = scaledCount > 0 ? std::exp(logSum / scaledCount)
                                    : *std::max_element(groups.initialTension.begin(),
                                                        groups.initialTension.end());
    problem.scaleRow = !problem.gravity && scaledCount > 0;
    out.prestressScale = problem.scale;

    const int n = problem.unknowns(), m = problem.equations();
    PoseState pose = PoseState::design(scene);
    Eigen::VectorXd eta = Eigen::VectorXd::Zero(G);
    auto residualAt = [&](const PoseState& p, const Eigen::VectorXd& e) {
        return problem.residual(p, e);
    };
    Eigen::VectorXd r = residualAt(pose, eta);
    double lambda = 1e-6;
    constexpr double h = 1e-7;
    for (int it = 0;; ++it) {
        out.iterations = it;
        out.residual = maxAbs(r.head(6 * problem.bodies));
        if (out.residual <= options.tolerance &&
            (!problem.scaleRow || std::abs(r[m - 1]) <= 1e-12)) {
            out.converged = true;
            break;
        }
        if (it == options.maxIterations) {
            out.problem = "no balanced form was reached in " + std::to_string(it) + " iterations";
            break;
        }
        // Jacobian by central differences in the scaled unknowns.
        Eigen::MatrixXd J(m, n);
        for (int k = 0; k < n; ++k) {
            if (k < 6 * problem.bodies) {
                Eigen::VectorXd dz = Eigen::VectorXd::Zero(6 * problem.bodies);
                dz[k] = h;
                const Eigen::VectorXd rp = residualAt(problem.moved(pose, dz), eta);
                dz[k] = -h;
                const Eigen::VectorXd rm = residualAt(problem.moved(pose, dz), eta);
                J.col(k) = (rp - rm) / (2.0 * h);
            } else {
                Eigen::VectorXd e = eta;
                e[k - 6 * problem.bodies] += h;
                const Eigen::VectorXd rp = residualAt(pose, e);
                e[k - 6 * problem.bodies] -= 2.0 * h;
                const Eigen::VectorXd rm = residualAt(pose, e);
                J.col(k) = (rp - rm) / (2.0 * h);
            }
        }
        // Minimum-norm damped step δ = −Jᵀ (J Jᵀ + λ I)⁻¹ r: no motion along what the balance does
        // not ask for, so the iteration stays at the nearest solution.
        const Eigen::MatrixXd JJt = J * J.transpose();
        const double diag = std::max(JJt.diagonal().maxCoeff(), 1e-300);
        bool accepted = false;
        for (int attempt = 0; attempt < 12 && !accepted; ++attempt) {
            Eigen::MatrixXd M = JJt;
            M.diagonal().array() += lambda * diag;
            const Eigen::VectorXd y = M.ldlt().solve(r);
            Eigen::VectorXd step = -(J.transpose() * y);
            if (!step.allFinite()) {
                lambda *= 10.0;
                continue;
            }
            double limit = 1.0;
            for (int i = 0; i < problem.bodies; ++i) {
                limit = std::min(limit, 0.1 / std::max(step.segment<3>(6 * i).norm(), 1e-300));
                limit = std::min(limit, 0.2 / std::max(step.segment<3>(6 * i + 3).norm(), 1e-300));
            }
            if (G > 0)
                limit = std::min(limit, 0.5 / std::max(maxAbs(step.tail(G)), 1e-300));
            step *= limit;
            const PoseState trialPose = problem.moved(pose, step.head(6 * problem.bodies));
            const Eigen::VectorXd trialEta = eta + step.tail(G);
            const Eigen::VectorXd trial = residualAt(trialPose, trialEta);
            if (trial.norm() < r.norm()) {
                pose = trialPose;
                eta = trialEta;
                r = trial;
                lambda = std::max(lambda / 10.0, 1e-14);
                accepted = true;
            } else {
                lambda *= 10.0;
            }
        }
        if (!accepted) {
            out.problem = "the balance cannot be improved further (residual " +
                          std::to_string(out.residual) +
                          " of the prestress scale): no balanced form nearby";
            break;
        }
    }
    for (Eigen::Matrix3d& R : pose.rotation)
        R = Eigen::Quaterniond(R).normalized().toRotationMatrix();
    out.poses.resize(scene.bodies.size());
    for (size_t i = 0; i < scene.bodies.size(); ++i) {
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        t.linear() = pose.rotation[i];
        t.translation() = pose.com[i] - pose.rotation[i] * scene.bodies[i].com;
        out.poses[i] = t;
    }
    out.groupTensions.resize(static_cast<size_t>(G));
    for (int g = 0; g < G; ++g)
        out.groupTensions[static_cast<size_t>(g)] =
            groups.initialTension[static_cast<size_t>(g)] * std::exp(eta[g]);
    if (out.converged) {
        for (int g = 0; g < G; ++g)
            if (groups.scaled[static_cast<size_t>(g)] &&
                out.groupTensions[static_cast<size_t>(g)] <
                    options.minTensionFraction * problem.scale) {
                out.converged = false;
                out.problem = "a balanced form nearby needs a string to go slack";
                break;
            }
    }
    if (out.converged) {
        for (size_t i = 0; i < scene.bodies.size(); ++i) {
            const double turn = Eigen::AngleAxisd(pose.rotation[i]).angle();
            const double shift = (pose.com[i] - scene.bodies[i].com).norm();
            if (turn > options.maxRotation || shift > options.maxTranslation * problem.Lc) {
                out.converged = false;
                out.problem = "the nearest balanced form is far from the design (a part turns " +
                              std::to_string(std::lround(turn * 180.0 / std::numbers::pi)) + "°)";
                break;
            }
        }
    }
    return finish();
}

// --- Document -----------------------------------------------------------------------------------

namespace {

// The rigid motion (rotation R, translation t) that best maps the points `from` onto `to` with the
// given weights (Kabsch).
Eigen::Isometry3d rigidFit(const std::vector<Eigen::Vector3d>& from,
                           const std::vector<Eigen::Vector3d>& to,
                           const std::vector<double>& weight) {
    double W = 0.0;
    Eigen::Vector3d cf = Eigen::Vector3d::Zero(), ct = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < from.size(); ++i) {
        W += weight[i];
        cf += weight[i] * from[i];
        ct += weight[i] * to[i];
    }
    Eigen::Isometry3d fit = Eigen::Isometry3d::Identity();
    if (!(W > 0.0))
        return fit;
    cf /= W;
    ct /= W;
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    for (size_t i = 0; i < from.size(); ++i)
        H += weight[i] * (from[i] - cf) * (to[i] - ct).transpose();
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    if (from.size() >= 3) {
        Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
        Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
        D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
        R = svd.matrixV() * D * svd.matrixU().transpose();
    }
    fit.linear() = R;
    fit.translation() = ct - R * cf;
    return fit;
}

// The sphere ends of the collision capsules that touch the ground (within the static analysis'
// contact distance) at the design: body, centre (world, design), radius.
struct GroundTouch {
    size_t body = 0;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double radius = 0.0;
};
std::vector<GroundTouch> groundTouches(const Scene& scene, double ground, double distance) {
    const Eigen::Vector3d up = upDirection(scene);
    std::vector<GroundTouch> out;
    for (size_t i = 0; i < scene.bodies.size(); ++i)
        for (const Capsule& c : scene.bodies[i].collision)
            for (const Eigen::Vector3d& end : {c.a, c.b})
                if (up.dot(end) - c.radius - ground <= distance)
                    out.push_back({i, end, c.radius});
    return out;
}

// The rigid motion that puts the touching points of the moved design back on the ground: turns the
// plane through them level (three or more) and lifts or lowers the lowest to its height before.
Eigen::Isometry3d levelOnGround(const Scene& scene, const std::vector<GroundTouch>& touches,
                                const std::vector<Eigen::Isometry3d>& delta) {
    const Eigen::Vector3d up = upDirection(scene);
    double before = std::numeric_limits<double>::infinity();
    std::vector<Eigen::Vector3d> moved;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const GroundTouch& t : touches) {
        before = std::min(before, up.dot(t.centre) - t.radius);
        moved.push_back(delta[t.body] * t.centre);
        centroid += moved.back() / static_cast<double>(touches.size());
    }
    Eigen::Isometry3d level = Eigen::Isometry3d::Identity();
    if (moved.size() >= 3) {
        Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
        for (const Eigen::Vector3d& p : moved)
            cov += (p - centroid) * (p - centroid).transpose();
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
        // A plane only when the points span one (not all on a line).
        if (es.eigenvalues()[1] > 1e-12 * std::max(es.eigenvalues()[2], 1e-300)) {
            Eigen::Vector3d normal = es.eigenvectors().col(0);
            if (normal.dot(up) < 0.0)
                normal = -normal;
            const Eigen::Matrix3d R =
                Eigen::Quaterniond::FromTwoVectors(normal, up).toRotationMatrix();
            level.linear() = R;
            level.translation() = centroid - R * centroid;
        }
    }
    double after = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < touches.size(); ++k)
        after = std::min(after, up.dot(level * moved[k]) - touches[k].radius);
    Eigen::Isometry3d lift = Eigen::Isometry3d::Identity();
    lift.translation() = (before - after) * up;
    return lift * level;
}

QString fmt(double v, int decimals) {
    return QString::number(v, 'f', decimals);
}

} // namespace

DocumentFormFind findForm(const model::Document& document, const FormFindOptions& options) {
    DocumentFormFind out;
    AdapterOptions adapter;
    adapter.ground = false;
    AdapterMap map;
    const Scene scene = sceneFromDocument(document, adapter, &map);
    if (scene.cables.empty()) {
        out.message =
            QStringLiteral("Nothing to form-find: the design has no strings. Nothing was changed.");
        return out;
    }

    // The prestress is the strings' alone: one tension group per stringing. Hooks carry the weight,
    // which the check balances through the prestress stiffness; they are left out here, and a rope
    // hook afterwards gets the length it spans, so that it neither sags nor pulls the form away.
    double pretensionSum = 0.0;
    int pretensioned = 0;
    for (const model::Stringing& s : document.stringings())
        if (s.material.pretensionN > 0.0) {
            pretensionSum += s.material.pretensionN;
            ++pretensioned;
        }
    if (pretensioned == 0) {
        out.message = QStringLiteral(
            "No string has a pretension: Find Form balances the strings' prestress. Give the "
            "stringings a pretension first (Properties → Pretension, in N). Nothing was changed.");
        return out;
    }
    const double fallback = pretensionSum / pretensioned;
    Scene prestress = scene;
    prestress.cables.clear();
    TensionGroups groups;
    std::unordered_map<quint64, int> groupOfStringing;
    std::vector<model::StringingId> stringingOfGroup;
    for (size_t j = 0; j < map.cables.size(); ++j) {
        const CableSource& src = map.cables[j];
        if (src.kind != CableSource::Kind::String)
            continue;
        auto [it, inserted] = groupOfStringing.try_emplace(
            src.stringing.value, static_cast<int>(groups.initialTension.size()));
        if (inserted) {
            const model::Stringing* s = document.stringing(src.stringing);
            groups.initialTension.push_back(
                s && s->material.pretensionN > 0.0 ? s->material.pretensionN : fallback);
            groups.scaled.push_back(1);
            stringingOfGroup.push_back(src.stringing);
        }
        groups.cableGroup.push_back(it->second);
        prestress.cables.push_back(scene.cables[j]);
    }
    if (groupOfStringing.empty()) {
        out.message =
            QStringLiteral("Nothing to form-find: no strings join two parts. Nothing was changed.");
        return out;
    }

    FormFindOptions o = options;
    o.gravity = false;
    const FormFindResult found = findForm(prestress, groups, o);
    out.iterations = found.iterations;
    out.residual = found.residual;
    out.prestressScaleN = found.prestressScale;
    out.milliseconds = found.milliseconds;
    if (!found.converged) {
        out.message =
            QStringLiteral("No prestressed form near this design: %1. Nothing was changed.")
                .arg(QString::fromStdString(found.problem));
        return out;
    }

    // The prestress fixes the form, not where it is: put it back where it was (the centres of mass
    // fitted by weight) and, when it stood on the ground, on the same points of the ground.
    std::vector<Eigen::Isometry3d> delta = found.poses;
    {
        std::vector<Eigen::Vector3d> from, to;
        std::vector<double> w;
        for (size_t i = 0; i < scene.bodies.size(); ++i) {
            from.push_back(delta[i] * scene.bodies[i].com);
            to.push_back(scene.bodies[i].com);
            w.push_back(scene.bodies[i].mass);
        }
        const Eigen::Isometry3d fit = rigidFit(from, to, w);
        for (Eigen::Isometry3d& d : delta)
            d = fit * d;
        const double ground = document.scene().groundHeightMm * kMetresPerMm;
        const std::vector<GroundTouch> touches =
            groundTouches(scene, ground, StaticOptions{}.groundContactDistance);
        if (!touches.empty()) {
            const Eigen::Isometry3d seat = levelOnGround(scene, touches, delta);
            for (Eigen::Isometry3d& d : delta)
                d = seat * d;
        }
    }

    double maxMove = 0.0, maxTurn = 0.0;
    for (size_t i = 0; i < map.bodies.size(); ++i) {
        const model::Hoop* hoop = document.hoop(map.bodies[i]);
        if (!hoop)
            continue;
        DocumentFormFind::Part part;
        part.id = hoop->id;
        part.name =
            hoop->name.isEmpty() ? QStringLiteral("hoop %1").arg(hoop->id.value) : hoop->name;
        const Eigen::Isometry3d now = currentHoopTransform(map.designTransforms[i], delta[i]);
        part.pose = model::Pose::fromIsometry(now);
        part.translationMm =
            (delta[i] * scene.bodies[i].com - scene.bodies[i].com).norm() / kMetresPerMm;
        part.rotationDeg = Eigen::AngleAxisd(delta[i].linear()).angle() * 180.0 / std::numbers::pi;
        maxMove = std::max(maxMove, part.translationMm);
        maxTurn = std::max(maxTurn, part.rotationDeg);
        out.parts.push_back(part);
    }
    for (size_t g = 0; g < groups.initialTension.size(); ++g) {
        const model::Stringing* s = document.stringing(stringingOfGroup[g]);
        out.stringings.push_back(
            {stringingOfGroup[g],
             s && !s->name.isEmpty()
                 ? s->name
                 : QStringLiteral("stringing %1").arg(stringingOfGroup[g].value),
             found.groupTensions[g]});
    }
    for (const model::Hook& hook : document.hooks()) {
        const int body = map.bodyOf(hook.hoop);
        if (hook.kind != model::HookKind::Rope || body < 0)
            continue;
        model::Hook h = hook;
        const Eigen::Isometry3d now = currentHoopTransform(
            map.designTransforms[static_cast<size_t>(body)], delta[static_cast<size_t>(body)]);
        h.lengthMm = (now * h.localPoint - h.position).norm();
        out.hooks.push_back(h);
    }
    out.ok = true;
    out.message =
        QStringLiteral(
            "Found a prestressed form in %1 iterations: parts moved up to %2 mm and turned up to "
            "%3°; balanced to %4 of the prestress (%5 N)")
            .arg(found.iterations)
            .arg(fmt(maxMove, 2), fmt(maxTurn, 2))
            .arg(found.residual, 0, 'g', 2)
            .arg(fmt(found.prestressScale, 2));
    return out;
}

void applyForm(model::Document& document, const DocumentFormFind& form) {
    if (!form.ok)
        return;
    model::UndoMacro macro(document.undoStack(), QStringLiteral("Find form"));
    for (const DocumentFormFind::Part& part : form.parts)
        if (const model::Hoop* hoop = document.hoop(part.id); hoop && !(hoop->pose == part.pose))
            document.undoStack().push(new model::MoveHoopCommand(document, part.id, part.pose, 0));
    for (const DocumentFormFind::StringingTension& s : form.stringings)
        if (const model::Stringing* stringing = document.stringing(s.id)) {
            model::StringMaterial material = stringing->material;
            material.pretensionN = s.pretensionN;
            document.undoStack().push(
                new model::EditStringMaterialCommand(document, s.id, material));
        }
    for (const model::Hook& h : form.hooks)
        if (document.hook(h.id))
            document.undoStack().push(new model::EditHookCommand(document, h));
}

} // namespace physics
