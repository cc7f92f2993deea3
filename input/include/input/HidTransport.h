// HidTransport: the HID access WiiMote and SpaceMouse code is written against — enumerate by
// vendor/product, open by path, write an output report (byte 0 = report id), read an input report
// with a timeout. makeHidapiTransport() is the real one (hidapi's hidraw backend, kept private);
// ScriptedHidTransport is the test double: queued input reports, recorded output reports and a
// scripted disconnect.
#pragma once

#include <QByteArray>
#include <QList>
#include <QString>

#include <deque>
#include <memory>

namespace input {

struct HidDeviceInfo {
    QString path;
    quint16 vendorId = 0;
    quint16 productId = 0;
    QString product;
    QString serial;
};

class HidTransport {
public:
    virtual ~HidTransport();
    virtual QList<HidDeviceInfo> enumerate(quint16 vendorId, quint16 productId) = 0;
    virtual bool open(const QString& path) = 0;
    virtual void close() = 0;
    virtual bool isOpen() const = 0;
    /// Bytes written, or -1 on error.
    virtual int write(const QByteArray& report) = 0;
    /// One input report into `report`: its size, 0 on timeout, -1 on error (device gone).
    virtual int read(QByteArray& report, int timeoutMs) = 0;
    virtual QString lastError() const = 0;
};

/// hidapi (hidraw) implementation; hid_init/hid_exit are reference counted across instances.
std::unique_ptr<HidTransport> makeHidapiTransport();

class ScriptedHidTransport : public HidTransport {
public:
    QList<HidDeviceInfo> devices;        ///< what enumerate() finds (filtered by ids)
    std::deque<QByteArray> inputReports; ///< read() pops these, then times out
    QList<QByteArray> outputReports;     ///< every write(), in order
    bool disconnectWhenDrained = false;  ///< read() fails once inputReports is empty
    bool failOpen = false;

    QList<HidDeviceInfo> enumerate(quint16 vendorId, quint16 productId) override;
    bool open(const QString& path) override;
    void close() override { open_ = false; }
    bool isOpen() const override { return open_; }
    int write(const QByteArray& report) override;
    int read(QByteArray& report, int timeoutMs) override;
    QString lastError() const override { return error_; }

    void queue(const QByteArray& report) { inputReports.push_back(report); }
    /// Unplug now: read/write fail and the device disappears from enumerate().
    void unplug();
    QString openedPath;

private:
    bool open_ = false;
    bool unplugged_ = false;
    QString error_;
};

} // namespace input
