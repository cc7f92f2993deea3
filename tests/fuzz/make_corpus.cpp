// make_corpus: writes the seed corpora committed under tests/fuzz/corpus/ (run once by hand when a
// format changes: build-fuzz/bin/make_corpus tests/fuzz/corpus resources/examples). Samples are
// small and real: NatNet packets from the simulator's encoder for every version fuzz_natnet knows,
// WiiMote reports as tests/input/tst_wiimote.cpp sends them, the examples compacted, and pattern
// formulas (the built-ins written as formulas, and a few more).
#include "input/NatNetCodec.h"
#include "model/Patterns.h"
#include "model/SculptFile.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>

#include <cstdio>

using namespace input::natnet;

namespace {

bool put(const QString& dir, const QString& name, const QByteArray& bytes) {
    QDir().mkpath(dir);
    QFile f(dir + QLatin1Char('/') + name);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate) || f.write(bytes) != bytes.size()) {
        std::fprintf(stderr, "make_corpus: cannot write %s\n", qPrintable(f.fileName()));
        return false;
    }
    return true;
}

QByteArray bytes(std::initializer_list<int> values) {
    QByteArray b;
    for (int v : values)
        b.append(char(v));
    return b;
}

QByteArray lengthPrefixed(std::initializer_list<QByteArray> reports) {
    QByteArray out;
    for (const QByteArray& r : reports)
        out.append(char(r.size())).append(r);
    return out;
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: make_corpus CORPUS_DIR EXAMPLES_DIR\n");
        return 2;
    }
    const QString root = QString::fromLocal8Bit(argv[1]);
    bool ok = true;

    // NatNet: byte 0 is the index into fuzz_natnet's version table, then one datagram.
    const Version versions[] = {{2, 0, 0, 0},  {2, 1, 0, 0}, {2, 3, 0, 0}, {2, 5, 0, 0},
                                {2, 6, 0, 0},  {2, 7, 0, 0}, {2, 9, 0, 0}, {2, 10, 0, 0},
                                {2, 11, 0, 0}, {3, 0, 0, 0}, {3, 1, 0, 0}, {4, 0, 0, 0},
                                {4, 1, 0, 0}};
    Frame f;
    f.frameNumber = 42;
    for (int i = 0; i < 2; ++i) {
        RigidBody rb;
        rb.id = i + 1;
        rb.position = Eigen::Vector3f(0.2f * i, 1.2f, -0.1f);
        rb.orientation = Eigen::Quaternionf(Eigen::AngleAxisf(0.5f * i, Eigen::Vector3f::UnitY()));
        rb.meanError = 0.0005f;
        rb.trackingValid = i == 0;
        f.rigidBodies.push_back(rb);
    }
    f.markerSets.push_back(
        {QStringLiteral("wand"), {Eigen::Vector3f(0, 1, 0), Eigen::Vector3f(0.01f, 1, 0)}});
    f.otherMarkers.push_back(Eigen::Vector3f(0.5f, 0.5f, 0.5f));
    Skeleton s;
    s.id = 9;
    s.rigidBodies.push_back(f.rigidBodies[0]);
    f.skeletons.push_back(s);
    f.labeledMarkers.push_back({5, Eigen::Vector3f(1, 2, 3), 0.01f, 0, 0.001f});
    f.timestamp = 12.5;
    ModelDefinitions defs;
    defs.rigidBodies.push_back({QStringLiteral("right hand"), 1, -1, Eigen::Vector3f::Zero()});
    defs.rigidBodies.push_back({QStringLiteral("left hand"), 2, -1, Eigen::Vector3f(0, 0.01f, 0)});
    defs.markerSetNames.push_back(QStringLiteral("wand"));
    for (int i = 0; i < int(std::size(versions)); ++i) {
        const Version v = versions[i];
        const QString tag = QStringLiteral("%1_%2").arg(v.major).arg(v.minor);
        const QByteArray prefix(1, char(i));
        ok &= put(root + "/fuzz_natnet", "frame_" + tag, prefix + encodeFrame(f, v));
        ok &= put(root + "/fuzz_natnet", "modeldef_" + tag, prefix + encodeModelDef(defs, v));
        ServerDescription info;
        info.appName = QStringLiteral("Motive");
        info.natnetVersion = v;
        info.dataPort = 1511;
        ok &= put(root + "/fuzz_natnet", "serverinfo_" + tag, prefix + encodeServerInfo(info));
    }
    ok &= put(root + "/fuzz_natnet", "frame_empty_4_1",
              QByteArray(1, char(12)) + encodeFrame(Frame{}, versions[12]));

    // WiiMote: length-prefixed report sequences.
    QByteArray calibration = bytes(
        {0x21, 0x00, 0x00, (8 - 1) << 4, 0x00, 0x16, 125, 126, 127, 0x00, 150, 152, 154, 0x00});
    calibration.resize(22, '\0');
    const QByteArray accel = bytes({0x31, 0x00 | (2 << 5), 0x08 | (1 << 5), 125, 126, 127});
    const QByteArray accelA = bytes({0x31, 0x00, 0x08, 150, 126, 127});
    const QByteArray status = bytes({0x20, 0x00, 0x00, 0x10, 0x00, 0x00, 0x00, 0xc8});
    const QByteArray buttons = bytes({0x30, 0x00, 0x04});
    const QByteArray ack = bytes({0x22, 0x00, 0x00, 0x12, 0x00});
    ok &= put(root + "/fuzz_wiimote", "calibration_then_accel",
              lengthPrefixed({calibration, accel, accelA}));
    ok &= put(root + "/fuzz_wiimote", "status_buttons_ack", lengthPrefixed({status, buttons, ack}));
    ok &= put(root + "/fuzz_wiimote", "accel_only", lengthPrefixed({accel}));
    QByteArray blank = calibration;
    for (int i = 6; i < 14; ++i)
        blank[i] = char(0xff);
    ok &= put(root + "/fuzz_wiimote", "blank_eeprom", lengthPrefixed({blank, accel}));

    // .sculpt: the examples (but the large one), compacted.
    const QDir examples(QString::fromLocal8Bit(argv[2]));
    for (const QFileInfo& info :
         examples.entryInfoList({QStringLiteral("*.sculpt")}, QDir::Files)) {
        if (info.size() > 20000)
            continue;
        QFile in(info.absoluteFilePath());
        if (!in.open(QIODevice::ReadOnly)) {
            ok = false;
            continue;
        }
        const QJsonDocument json = QJsonDocument::fromJson(in.readAll());
        ok &= put(root + "/fuzz_sculpt_file", info.fileName(), json.toJson(QJsonDocument::Compact));
    }
    model::DocumentData empty;
    ok &= put(root + "/fuzz_sculpt_file", "empty.sculpt", model::SculptFile::write(empty));

    // Pattern formulas: two count bytes (n - 1, m - 1), then the text: every built-in written as
    // a formula, and a few of the language's other forms.
    const QByteArray counts = bytes({11, 7});
    for (const QString& name : model::PatternRegistry::instance().names())
        ok &= put(root + "/fuzz_pattern_formula", "builtin_" + name,
                  counts + model::builtInFormula(name).toUtf8());
    const std::pair<const char*, const char*> formulas[] = {
        {"affine", "j = (3*i + 5) mod m"},
        {"floor", "j = floor(i * m / n)"},
        {"one_line_parameter", "j = (i + k) mod n, k in [0, n)"},
        {"everything", "# all of it\nproportional\nk = 2 in [1, N)\nj = if i < N / 2 then "
                       "max(0, i - k) else min(N - 1, abs(i - gcd(k, N)))\n"
                       "(i, ceil(i / 2)) if not (i == 0 or i mod 3 != 1) and i >= 1; j = 0"},
        {"error_index", "j = i + 1"},
        {"error_syntax", "(i + 1, (i + k) mod N"},
    };
    for (const auto& [name, text] : formulas)
        ok &= put(root + "/fuzz_pattern_formula", QString::fromLatin1(name),
                  counts + QByteArray(text));
    return ok ? 0 : 1;
}
