// NatNetSimScript: scripted rigid-body motion for the NatNet simulator, and its JSON form.
#include "input/NatNetSimScript.h"

#include "input/WiiMoteProtocol.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace input {

namespace {

bool vec(const QJsonValue& v, int n, double* out) {
    const QJsonArray a = v.toArray();
    if (a.size() != n)
        return false;
    for (int i = 0; i < n; ++i) {
        if (!a[i].isDouble() || !std::isfinite(a[i].toDouble()))
            return false;
        out[i] = a[i].toDouble();
    }
    return true;
}

template <typename T> std::optional<T> fail(QString* error, const QString& why) {
    if (error)
        *error = why;
    return std::nullopt;
}

} // namespace

natnet::RigidBody SimRigidBody::poseAt(double t) const {
    natnet::RigidBody rb;
    rb.id = id;
    rb.trackingValid = true;
    Eigen::Vector3d p = center;
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    if (isCircle) {
        const double phase = 2.0 * std::numbers::pi * t / std::max(periodS, 1e-3);
        const double c = radius * std::cos(phase), s = radius * std::sin(phase);
        Eigen::Vector3d axis;
        if (plane == QLatin1String("xy")) {
            p += Eigen::Vector3d(c, s, 0.0);
            axis = Eigen::Vector3d::UnitZ();
        } else if (plane == QLatin1String("yz")) {
            p += Eigen::Vector3d(0.0, c, s);
            axis = Eigen::Vector3d::UnitX();
        } else {
            p += Eigen::Vector3d(c, 0.0, s);
            axis = -Eigen::Vector3d::UnitY();
        }
        q = Eigen::AngleAxisd(phase, axis);
    } else if (!keyframes.empty()) {
        const double span = keyframes.back().t - keyframes.front().t;
        double tt = t + keyframes.front().t;
        if (loop && span > 0.0)
            tt = keyframes.front().t + std::fmod(t, span);
        const auto next = std::upper_bound(keyframes.begin(), keyframes.end(), tt,
                                           [](double v, const SimKeyframe& k) { return v < k.t; });
        if (next == keyframes.begin()) {
            p = keyframes.front().position;
            q = keyframes.front().orientation;
        } else if (next == keyframes.end()) {
            p = keyframes.back().position;
            q = keyframes.back().orientation;
        } else {
            const SimKeyframe& a = *(next - 1);
            const SimKeyframe& b = *next;
            const double u = b.t > a.t ? (tt - a.t) / (b.t - a.t) : 0.0;
            p = a.position + u * (b.position - a.position);
            q = a.orientation.slerp(u, b.orientation);
        }
    }
    rb.position = p.cast<float>();
    rb.orientation = q.normalized().cast<float>();
    return rb;
}

NatNetSimScript NatNetSimScript::defaultCircle() {
    NatNetSimScript s;
    SimRigidBody right;
    right.id = 1;
    right.name = QStringLiteral("right hand");
    s.rigidBodies.push_back(right);
    return s;
}

std::optional<NatNetSimScript> NatNetSimScript::fromJson(const QByteArray& json, QString* error) {
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
    if (!doc.isObject())
        return fail<NatNetSimScript>(
            error, QStringLiteral("not a JSON object: %1").arg(parseError.errorString()));
    const QJsonArray bodies = doc.object().value(QStringLiteral("rigidBodies")).toArray();
    if (bodies.isEmpty() || bodies.size() > 256)
        return fail<NatNetSimScript>(error,
                                     QStringLiteral("\"rigidBodies\" must list 1 to 256 bodies"));
    NatNetSimScript script;
    for (const QJsonValue& value : bodies) {
        const QJsonObject o = value.toObject();
        SimRigidBody b;
        b.id = o.value(QStringLiteral("id")).toInt(int(script.rigidBodies.size()) + 1);
        b.name = o.value(QStringLiteral("name")).toString(QStringLiteral("body %1").arg(b.id));
        b.loop = o.value(QStringLiteral("loop")).toBool(true);
        if (o.contains(QStringLiteral("circle"))) {
            const QJsonObject c = o.value(QStringLiteral("circle")).toObject();
            double center[3] = {0, 0, 0};
            if (c.contains(QStringLiteral("center")) &&
                !vec(c.value(QStringLiteral("center")), 3, center))
                return fail<NatNetSimScript>(
                    error, QStringLiteral("%1: circle.center must be 3 numbers").arg(b.name));
            b.center = Eigen::Vector3d(center[0], center[1], center[2]);
            b.radius = c.value(QStringLiteral("radius")).toDouble(b.radius);
            b.periodS = c.value(QStringLiteral("periodS")).toDouble(b.periodS);
            b.plane = c.value(QStringLiteral("plane")).toString(b.plane);
            if (!(b.periodS > 0.0) || !std::isfinite(b.radius) ||
                !QStringList{QStringLiteral("xy"), QStringLiteral("xz"), QStringLiteral("yz")}
                     .contains(b.plane))
                return fail<NatNetSimScript>(
                    error,
                    QStringLiteral("%1: bad circle (periodS > 0, plane xy|xz|yz)").arg(b.name));
        } else {
            b.isCircle = false;
            const QJsonArray keys = o.value(QStringLiteral("keyframes")).toArray();
            if (keys.isEmpty() || keys.size() > 100000)
                return fail<NatNetSimScript>(
                    error, QStringLiteral("%1: needs \"circle\" or \"keyframes\"").arg(b.name));
            for (const QJsonValue& kv : keys) {
                const QJsonObject k = kv.toObject();
                SimKeyframe f;
                double p[3], q[4] = {1, 0, 0, 0};
                if (!k.value(QStringLiteral("t")).isDouble() ||
                    !vec(k.value(QStringLiteral("position")), 3, p) ||
                    (k.contains(QStringLiteral("orientation")) &&
                     !vec(k.value(QStringLiteral("orientation")), 4, q)))
                    return fail<NatNetSimScript>(
                        error,
                        QStringLiteral("%1: keyframe needs t and position [x,y,z]").arg(b.name));
                f.t = k.value(QStringLiteral("t")).toDouble();
                f.position = Eigen::Vector3d(p[0], p[1], p[2]);
                f.orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
                if (f.orientation.norm() < 1e-9)
                    return fail<NatNetSimScript>(error,
                                                 QStringLiteral("%1: zero quaternion").arg(b.name));
                f.orientation.normalize();
                b.keyframes.push_back(f);
            }
            std::stable_sort(b.keyframes.begin(), b.keyframes.end(),
                             [](const SimKeyframe& x, const SimKeyframe& y) { return x.t < y.t; });
        }
        script.rigidBodies.push_back(b);
    }
    const QJsonValue eventsValue = doc.object().value(QStringLiteral("events"));
    if (!eventsValue.isUndefined() && !eventsValue.isArray())
        return fail<NatNetSimScript>(error, QStringLiteral("\"events\" must be an array"));
    const QJsonArray events = eventsValue.toArray();
    if (events.size() > 100000)
        return fail<NatNetSimScript>(error, QStringLiteral("at most 100000 events"));
    for (const QJsonValue& value : events) {
        const QJsonObject o = value.toObject();
        SimButtonEvent e;
        const QJsonValue t = o.value(QStringLiteral("t"));
        if (!t.isDouble() || !std::isfinite(t.toDouble()) || t.toDouble() < 0.0)
            return fail<NatNetSimScript>(error,
                                         QStringLiteral("event needs a time \"t\" >= 0 (s)"));
        e.t = t.toDouble();
        const QJsonValue body = o.value(QStringLiteral("body"));
        const SimRigidBody* found = nullptr;
        for (const SimRigidBody& b : script.rigidBodies)
            if ((body.isDouble() && b.id == body.toInt()) ||
                (body.isString() && b.name == body.toString()))
                found = &b;
        if (!found)
            return fail<NatNetSimScript>(
                error,
                QStringLiteral("event at %1 s: \"body\" is not a body of the script").arg(e.t));
        e.bodyId = found->id;
        const QString button = o.value(QStringLiteral("button")).toString();
        e.mask = buttonBit(button);
        if (!e.mask)
            return fail<NatNetSimScript>(
                error, QStringLiteral("event at %1 s: unknown button '%2' (A, B, trigger, One, "
                                      "Two, Plus, Minus, Home, Up, Down, Left, Right or 0..15)")
                           .arg(e.t)
                           .arg(button));
        const QString state = o.value(QStringLiteral("state")).toString();
        if (state != QLatin1String("down") && state != QLatin1String("up"))
            return fail<NatNetSimScript>(
                error,
                QStringLiteral("event at %1 s: \"state\" must be \"down\" or \"up\"").arg(e.t));
        e.down = state == QLatin1String("down");
        script.events.push_back(e);
    }
    std::stable_sort(script.events.begin(), script.events.end(),
                     [](const SimButtonEvent& a, const SimButtonEvent& b) { return a.t < b.t; });
    return script;
}

quint32 NatNetSimScript::buttonBit(const QString& name) {
    static const std::pair<const char*, quint32> names[] = {
        {"a", wiimote::A},       {"b", wiimote::B},        {"trigger", wiimote::B},
        {"one", wiimote::One},   {"1", wiimote::One},      {"two", wiimote::Two},
        {"2", wiimote::Two},     {"plus", wiimote::Plus},  {"minus", wiimote::Minus},
        {"home", wiimote::Home}, {"up", wiimote::Up},      {"down", wiimote::Down},
        {"left", wiimote::Left}, {"right", wiimote::Right}};
    const QString key = name.trimmed().toLower();
    for (const auto& [text, bit] : names)
        if (key == QLatin1String(text))
            return bit;
    bool ok = false;
    const int bit = key.toInt(&ok);
    return ok && bit >= 0 && bit < 16 ? (1u << bit) : 0u;
}

quint32 NatNetSimScript::buttonsAt(qint32 bodyId, double t) const {
    quint32 held = 0;
    for (const SimButtonEvent& e : events) {
        if (e.t > t)
            break;
        if (e.bodyId == bodyId)
            held = e.down ? (held | e.mask) : (held & ~e.mask);
    }
    return held;
}

std::optional<NatNetSimScript> NatNetSimScript::load(const QString& path, QString* error) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return fail<NatNetSimScript>(
            error, QStringLiteral("cannot read %1: %2").arg(path, file.errorString()));
    return fromJson(file.read(16 * 1024 * 1024), error);
}

natnet::Frame NatNetSimScript::frameAt(double t, qint32 frameNumber) const {
    natnet::Frame f;
    f.frameNumber = frameNumber;
    f.timestamp = t;
    f.rigidBodies.reserve(rigidBodies.size());
    for (const SimRigidBody& b : rigidBodies)
        f.rigidBodies.push_back(b.poseAt(t));
    if (!events.empty()) {
        for (const SimRigidBody& b : rigidBodies) {
            if (std::none_of(events.begin(), events.end(),
                             [&](const SimButtonEvent& e) { return e.bodyId == b.id; }))
                continue;
            natnet::AnalogDevice d;
            d.id = b.id;
            const quint32 held = buttonsAt(b.id, t);
            d.channels.resize(16);
            for (int bit = 0; bit < 16; ++bit)
                d.channels[size_t(bit)] = (held >> bit) & 1u ? 1.0f : 0.0f;
            f.devices.push_back(std::move(d));
        }
    }
    return f;
}

natnet::ModelDefinitions NatNetSimScript::modelDefinitions() const {
    natnet::ModelDefinitions defs;
    for (const SimRigidBody& b : rigidBodies)
        defs.rigidBodies.push_back({b.name, b.id, -1, Eigen::Vector3f::Zero()});
    return defs;
}

} // namespace input
