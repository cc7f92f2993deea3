// fuzz_wiimote: the WiiMote input report decoder (input/WiiMoteProtocol.h) and WiiMoteDevice's
// report handling, on arbitrary bytes. Input layout: a sequence of reports, each one length byte
// (0..255) then that many bytes (the last report takes what is left). Checked beyond "no crash,
// no UB": decoded accelerations in g are finite, buttons stay within kButtonMask, a memory reply's
// data is no longer than its size field allows.
#include "input/HidTransport.h"
#include "input/WiiMoteDevice.h"
#include "input/WiiMoteProtocol.h"

#include <QCoreApplication>

#include <cstdio>
#include <cstdlib>
#include <memory>

using namespace input;

namespace {

[[noreturn]] void fail(const char* what) {
    std::fprintf(stderr, "fuzz_wiimote: %s\n", what);
    std::abort();
}

void checkG(const Eigen::Vector3d& g) {
    if (!g.allFinite())
        fail("acceleration in g is not finite");
}

void decodeOne(const QByteArray& report) {
    namespace wm = input::wiimote;
    if (const auto b = wm::buttons(report); b && (*b & ~wm::kButtonMask))
        fail("buttons outside kButtonMask");
    const std::optional<Eigen::Vector3i> raw = wm::rawAcceleration(report);
    if (raw) {
        for (int i = 0; i < 3; ++i)
            if ((*raw)[i] < 0 || (*raw)[i] > 1023)
                fail("raw acceleration is not 10 bits");
        checkG(wm::AccelCalibration{}.toG(*raw));
    }
    if (const auto reply = wm::memoryReply(report)) {
        if (reply->data.size() > 16 || reply->size < 0 || reply->size > 16)
            fail("memory reply larger than 16 bytes");
        if (const auto cal = wm::AccelCalibration::fromEeprom(reply->data); cal && raw)
            checkG(cal->toG(*raw));
    }
    (void)wm::status(report);
    // Calibration bytes straight from the fuzzer, as a broken EEPROM would give them.
    if (const auto cal = wm::AccelCalibration::fromEeprom(report.left(8)); cal && raw)
        checkG(cal->toG(*raw));
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
    static QCoreApplication app(*argc, *argv); // WiiMoteDevice owns QTimers
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    auto transport = std::make_unique<ScriptedHidTransport>();
    transport->devices.append({QStringLiteral("/dev/hidraw-fuzz"), wiimote::kVendorId,
                               wiimote::kProductIds[0], QStringLiteral("Nintendo RVL-CNT-01"),
                               QString()});
    ScriptedHidTransport* hid = transport.get();
    WiiMoteDevice device(std::move(transport), QStringLiteral("right hand"));
    device.setPollInterval(0);
    if (!device.connectFirst())
        fail("scripted WiiMote does not connect");

    size_t at = 0;
    while (at < size) {
        const size_t length = std::min<size_t>(data[at], size - at - 1);
        const QByteArray report(reinterpret_cast<const char*>(data + at + 1), qsizetype(length));
        at += 1 + length;
        decodeOne(report);
        // Half the reports go through the transport and poll(), half straight to handleReport.
        if (report.size() % 2)
            hid->queue(report);
        else
            device.handleReport(report);
        device.poll();
        checkG(device.acceleration());
        if (device.buttons() & ~wiimote::kButtonMask)
            fail("device buttons outside kButtonMask");
    }
    hid->unplug();
    device.poll();
    if (device.state() != WiiMoteDevice::State::Disconnected)
        fail("unplugged WiiMote still connected");
    return 0;
}
