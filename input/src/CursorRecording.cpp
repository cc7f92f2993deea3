// CursorRecording: JSON-lines recorder of CursorHub updates and the replay source.
#include "input/CursorRecording.h"

#include "input/CursorHub.h"

#include <QDateTime>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>

namespace input {

namespace {
const QString kFormat = QStringLiteral("stringsculpt-cursor-recording");
constexpr qsizetype kMaxLineBytes = 64 * 1024;
constexpr size_t kMaxUpdates = 50'000'000;
} // namespace

QByteArray encodeRecordedUpdate(const RecordedUpdate& u) {
    const CursorState& s = u.state;
    const QJsonObject o{
        {QStringLiteral("t"), double(u.offsetUs)},
        {QStringLiteral("name"), s.name},
        {QStringLiteral("p"), QJsonArray{s.position.x(), s.position.y(), s.position.z()}},
        {QStringLiteral("q"),
         QJsonArray{s.orientation.w(), s.orientation.x(), s.orientation.y(), s.orientation.z()}},
        {QStringLiteral("b"), double(s.buttons)},
        {QStringLiteral("v"), s.valid},
    };
    return QJsonDocument(o).toJson(QJsonDocument::Compact);
}

std::optional<RecordedUpdate> decodeRecordedUpdate(const QByteArray& line) {
    const QJsonDocument doc = QJsonDocument::fromJson(line);
    if (!doc.isObject())
        return std::nullopt;
    const QJsonObject o = doc.object();
    const QJsonArray p = o.value(QStringLiteral("p")).toArray(),
                     q = o.value(QStringLiteral("q")).toArray();
    if (!o.value(QStringLiteral("t")).isDouble() || !o.value(QStringLiteral("name")).isString() ||
        p.size() != 3 || q.size() != 4)
        return std::nullopt;
    RecordedUpdate u;
    u.offsetUs = qint64(o.value(QStringLiteral("t")).toDouble());
    u.state.name = o.value(QStringLiteral("name")).toString();
    u.state.position = Eigen::Vector3d(p[0].toDouble(), p[1].toDouble(), p[2].toDouble());
    u.state.orientation =
        Eigen::Quaterniond(q[0].toDouble(), q[1].toDouble(), q[2].toDouble(), q[3].toDouble());
    u.state.buttons = quint32(o.value(QStringLiteral("b")).toDouble());
    u.state.valid = o.value(QStringLiteral("v")).toBool();
    u.state.fields = CursorState::All;
    if (u.offsetUs < 0 || u.state.name.isEmpty() || !u.state.position.allFinite() ||
        !u.state.orientation.coeffs().allFinite() || u.state.orientation.norm() < 1e-9)
        return std::nullopt;
    return u;
}

CursorRecorder::CursorRecorder(CursorHub* hub, QObject* parent) : QObject(parent), m_hub(hub) {
    connect(hub, &CursorHub::cursorUpdated, this, &CursorRecorder::record);
}

CursorRecorder::~CursorRecorder() {
    stop();
}

bool CursorRecorder::start(const QString& path, QString* error) {
    stop();
    m_file.setFileName(path);
    if (!m_file.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
        if (error)
            *error = m_file.errorString();
        return false;
    }
    const QJsonObject header{
        {QStringLiteral("format"), kFormat},
        {QStringLiteral("version"), 1},
        {QStringLiteral("startedUtc"), QDateTime::currentDateTimeUtc().toString(Qt::ISODate)}};
    m_file.write(QJsonDocument(header).toJson(QJsonDocument::Compact) + '\n');
    m_count = 0;
    m_clock.start();
    return true;
}

void CursorRecorder::stop() {
    if (m_file.isOpen())
        m_file.close();
}

void CursorRecorder::record(const QString& cursorName) {
    if (!m_file.isOpen())
        return;
    const std::optional<CursorState> s = m_hub->state(cursorName);
    if (!s)
        return;
    m_file.write(encodeRecordedUpdate({m_clock.nsecsElapsed() / 1000, *s}) + '\n');
    if (++m_count % 256 == 0)
        m_file.flush();
}

ReplayCursorSource::ReplayCursorSource(QObject* parent) : CursorSource(parent) {
    m_timer.setTimerType(Qt::PreciseTimer);
    m_timer.setSingleShot(true);
    connect(&m_timer, &QTimer::timeout, this, &ReplayCursorSource::emitDue);
}

bool ReplayCursorSource::load(const QString& path, QString* error) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        if (error)
            *error = file.errorString();
        return false;
    }
    const QJsonObject header = QJsonDocument::fromJson(file.readLine(kMaxLineBytes)).object();
    if (header.value(QStringLiteral("format")).toString() != kFormat) {
        if (error)
            *error = QStringLiteral("%1 is not a cursor recording").arg(path);
        return false;
    }
    std::vector<RecordedUpdate> updates;
    m_skipped = 0;
    while (!file.atEnd() && updates.size() < kMaxUpdates) {
        const QByteArray line = file.readLine(kMaxLineBytes).trimmed();
        if (line.isEmpty())
            continue;
        if (auto u = decodeRecordedUpdate(line))
            updates.push_back(std::move(*u));
        else
            ++m_skipped;
    }
    setUpdates(std::move(updates));
    return true;
}

void ReplayCursorSource::setUpdates(std::vector<RecordedUpdate> updates) {
    stop();
    m_updates = std::move(updates);
    std::stable_sort(
        m_updates.begin(), m_updates.end(),
        [](const RecordedUpdate& a, const RecordedUpdate& b) { return a.offsetUs < b.offsetUs; });
    m_next = 0;
}

void ReplayCursorSource::start(double speed) {
    m_speed = speed;
    m_next = 0;
    m_clock.start();
    m_timer.start(0);
}

void ReplayCursorSource::stop() {
    m_timer.stop();
}

void ReplayCursorSource::emitDue() {
    const bool fast = !(m_speed > 0.0);
    const double nowUs = double(m_clock.nsecsElapsed()) / 1000.0 * (fast ? 0.0 : m_speed);
    const qint64 base = m_updates.empty() ? 0 : m_updates.front().offsetUs;
    for (int burst = 0; m_next < m_updates.size() && burst < 1000; ++burst) {
        const RecordedUpdate& u = m_updates[m_next];
        if (!fast && double(u.offsetUs - base) > nowUs)
            break;
        CursorState s = u.state;
        s.timestampUs = CursorHub::nowUs();
        ++m_next;
        emit cursorChanged(s);
    }
    if (m_next >= m_updates.size()) {
        emit finished();
        return;
    }
    int waitMs = 0;
    if (!fast) {
        const double dueUs = double(m_updates[m_next].offsetUs - base) / m_speed;
        const double elapsedUs = double(m_clock.nsecsElapsed()) / 1000.0;
        waitMs = int(std::clamp((dueUs - elapsedUs) / 1000.0, 0.0, 1000.0));
    }
    m_timer.start(waitMs);
}

} // namespace input
