// HidapiTransport: HidTransport over hidapi's hidraw backend (hid_enumerate, hid_open_path,
// hid_write, hid_read_timeout). The hidapi types stay in this file.
#include "input/HidTransport.h"

#include <hidapi.h>

#include <mutex>

namespace input {

namespace {

std::mutex g_initMutex;
int g_users = 0;

QString fromWide(const wchar_t* s) {
    return s ? QString::fromWCharArray(s) : QString();
}

class HidapiTransport final : public HidTransport {
public:
    HidapiTransport() {
        std::lock_guard lock(g_initMutex);
        if (g_users++ == 0)
            hid_init();
    }
    ~HidapiTransport() override {
        close();
        std::lock_guard lock(g_initMutex);
        if (--g_users == 0)
            hid_exit();
    }

    QList<HidDeviceInfo> enumerate(quint16 vendorId, quint16 productId) override {
        QList<HidDeviceInfo> found;
        hid_device_info* list = hid_enumerate(vendorId, productId);
        int guard = 0;
        for (hid_device_info* d = list; d && guard < 1024; d = d->next, ++guard)
            found.append({QString::fromLocal8Bit(d->path), d->vendor_id, d->product_id,
                          fromWide(d->product_string), fromWide(d->serial_number)});
        hid_free_enumeration(list);
        return found;
    }

    bool open(const QString& path) override {
        close();
        device_ = hid_open_path(path.toLocal8Bit().constData());
        if (!device_) {
            error_ =
                QStringLiteral("cannot open %1 (permissions? see docs/INPUT.md for the udev rule)")
                    .arg(path);
            return false;
        }
        return true;
    }

    void close() override {
        if (device_)
            hid_close(device_);
        device_ = nullptr;
    }

    bool isOpen() const override { return device_ != nullptr; }

    int write(const QByteArray& report) override {
        if (!device_)
            return -1;
        const int n = hid_write(device_, reinterpret_cast<const unsigned char*>(report.constData()),
                                size_t(report.size()));
        if (n < 0)
            error_ = fromWide(hid_error(device_));
        return n;
    }

    int read(QByteArray& report, int timeoutMs) override {
        if (!device_)
            return -1;
        unsigned char buffer[64];
        const int n = hid_read_timeout(device_, buffer, sizeof buffer, timeoutMs);
        if (n < 0) {
            error_ = fromWide(hid_error(device_));
            return -1;
        }
        report = QByteArray(reinterpret_cast<const char*>(buffer), n);
        return n;
    }

    QString lastError() const override { return error_; }

private:
    hid_device* device_ = nullptr;
    QString error_;
};

} // namespace

std::unique_ptr<HidTransport> makeHidapiTransport() {
    return std::make_unique<HidapiTransport>();
}

} // namespace input
