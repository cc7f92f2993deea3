// CursorCalibration: tracking space -> scene transform, its JSON form and validation.
// JSON: {"origin":[x,y,z], "scale":s, "axes":{"x":[..],"y":[..],"z":[..]}, "tipOffset":[x,y,z]}
#include "input/CursorCalibration.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>

namespace input {

namespace {

QJsonArray toArray(const Eigen::Vector3d& v) {
    return QJsonArray{v.x(), v.y(), v.z()};
}

bool fromArray(const QJsonValue& value, Eigen::Vector3d& out) {
    const QJsonArray a = value.toArray();
    if (a.size() != 3)
        return false;
    for (int i = 0; i < 3; ++i) {
        if (!a[i].isDouble())
            return false;
        out[i] = a[i].toDouble();
    }
    return out.allFinite();
}

bool fail(QString* error, const QString& why) {
    if (error)
        *error = why;
    return false;
}

} // namespace

CursorCalibration CursorCalibration::optiTrackYUpMetres() {
    CursorCalibration c;
    c.scale = 1000.0;
    c.axes << 1, 0, 0, 0, 0, -1, 0, 1, 0;
    return c;
}

Eigen::Vector3d CursorCalibration::applyToPoint(const Eigen::Vector3d& trackingPoint) const {
    return scale * (axes * (trackingPoint - origin));
}

Eigen::Vector3d CursorCalibration::toTracking(const Eigen::Vector3d& sceneMm) const {
    return axes.transpose() * (sceneMm / scale) + origin;
}

CursorCalibration CursorCalibration::withOrigin(const Eigen::Vector3d& trackingPoint) const {
    CursorCalibration c = *this;
    if (trackingPoint.allFinite())
        c.origin = trackingPoint;
    return c;
}

std::optional<CursorCalibration> CursorCalibration::fromThreePoints(const Eigen::Vector3d& origin,
                                                                    const Eigen::Vector3d& onX,
                                                                    const Eigen::Vector3d& onY,
                                                                    const CursorCalibration& base,
                                                                    QString* error) {
    auto refuse = [&](const QString& why) -> std::optional<CursorCalibration> {
        if (error)
            *error = why;
        return std::nullopt;
    };
    if (!origin.allFinite() || !onX.allFinite() || !onY.allFinite())
        return refuse(QStringLiteral("a point is not finite"));
    const Eigen::Vector3d ax = onX - origin, ay = onY - origin;
    const double shorter = std::min(ax.norm(), ay.norm());
    if (shorter <= 1e-9 * std::max(1.0, origin.norm()))
        return refuse(QStringLiteral("two of the points coincide"));
    const Eigen::Vector3d x = ax.normalized();
    const Eigen::Vector3d zRaw = x.cross(ay);
    if (zRaw.norm() < 0.01 * shorter)
        return refuse(QStringLiteral("the three points lie on one line"));
    const Eigen::Vector3d z = zRaw.normalized();
    const Eigen::Vector3d y = z.cross(x);
    CursorCalibration c = base;
    c.origin = origin;
    c.axes.row(0) = x.transpose();
    c.axes.row(1) = y.transpose();
    c.axes.row(2) = z.transpose();
    return c;
}

void CursorCalibration::apply(CursorState& state) const {
    const Eigen::Vector3d tip = state.position + state.orientation * tipOffset;
    state.position = applyToPoint(tip);
    state.orientation = (Eigen::Quaterniond(axes) * state.orientation).normalized();
}

QJsonObject CursorCalibration::toJson() const {
    QJsonObject axesJson{{QStringLiteral("x"), toArray(axes.row(0).transpose())},
                         {QStringLiteral("y"), toArray(axes.row(1).transpose())},
                         {QStringLiteral("z"), toArray(axes.row(2).transpose())}};
    return QJsonObject{{QStringLiteral("origin"), toArray(origin)},
                       {QStringLiteral("scale"), scale},
                       {QStringLiteral("axes"), axesJson},
                       {QStringLiteral("tipOffset"), toArray(tipOffset)}};
}

bool CursorCalibration::fromJson(const QJsonObject& json, QString* error) {
    CursorCalibration c;
    if (!fromArray(json.value(QStringLiteral("origin")), c.origin))
        return fail(error, QStringLiteral("origin must be an array of 3 finite numbers"));
    if (!json.value(QStringLiteral("scale")).isDouble())
        return fail(error, QStringLiteral("scale must be a number"));
    c.scale = json.value(QStringLiteral("scale")).toDouble();
    if (!std::isfinite(c.scale) || c.scale <= 0.0)
        return fail(error, QStringLiteral("scale must be positive"));
    const QJsonObject axesJson = json.value(QStringLiteral("axes")).toObject();
    const char* names[3] = {"x", "y", "z"};
    for (int r = 0; r < 3; ++r) {
        Eigen::Vector3d row;
        if (!fromArray(axesJson.value(QLatin1String(names[r])), row))
            return fail(error, QStringLiteral("axes.%1 must be an array of 3 finite numbers")
                                   .arg(QLatin1String(names[r])));
        c.axes.row(r) = row.transpose();
    }
    if ((c.axes * c.axes.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-3 ||
        c.axes.determinant() < 0.0)
        return fail(error, QStringLiteral("axes must be orthonormal and right-handed"));
    // Re-orthonormalise what was written with limited precision.
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(c.axes, Eigen::ComputeFullU | Eigen::ComputeFullV);
    c.axes = svd.matrixU() * svd.matrixV().transpose();
    if (json.contains(QStringLiteral("tipOffset")) &&
        !fromArray(json.value(QStringLiteral("tipOffset")), c.tipOffset))
        return fail(error, QStringLiteral("tipOffset must be an array of 3 finite numbers"));
    *this = c;
    return true;
}

bool CursorCalibration::operator==(const CursorCalibration& o) const {
    return origin == o.origin && scale == o.scale && axes == o.axes && tipOffset == o.tipOffset;
}

} // namespace input
