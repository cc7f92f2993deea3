// The devices panel (see DevicesDock.h).
#include "DevicesDock.h"

#include "input/CursorHub.h"
#include "input/CursorRecording.h"
#include "input/HidTransport.h"
#include "input/NatNetClient.h"
#include "input/NatNetCursorSource.h"
#include "input/SpaceMouse.h"
#include "input/WiiMoteDevice.h"
#include "input/WiiMoteProtocol.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonDocument>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QSpinBox>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

namespace app {

DevicesDock::DevicesDock(input::CursorHub& hub, QWidget* parent)
    : QDockWidget(tr("Devices"), parent), hub_(hub) {
    setObjectName(QStringLiteral("DevicesDock"));
    auto* page = new QWidget(this);
    auto* column = new QVBoxLayout(page);

    auto* optitrack = new QGroupBox(tr("OptiTrack (NatNet)"), page);
    auto* form = new QFormLayout(optitrack);
    server_ = new QLineEdit(QStringLiteral("127.0.0.1"), optitrack);
    server_->setToolTip(
        tr("Address of the computer running Motive (or stringsculpt-cli natnet-sim)"));
    port_ = new QSpinBox(optitrack);
    port_->setRange(1, 65535);
    port_->setValue(1510);
    port_->setToolTip(tr("Motive's command port (1510 unless changed)"));
    connect_ = new QPushButton(tr("Connect"), optitrack);
    natnetStatus_ = new QLabel(tr("not connected"), optitrack);
    natnetStatus_->setWordWrap(true);
    form->addRow(tr("Server:"), server_);
    form->addRow(tr("Command port:"), port_);
    form->addRow(connect_);
    form->addRow(natnetStatus_);
    column->addWidget(optitrack);
    connect(connect_, &QPushButton::clicked, this, [this] {
        if (natnet_) {
            disconnectNatNet();
            return;
        }
        QString error;
        if (!connectNatNet(server_->text(), quint16(port_->value()), &error))
            QMessageBox::warning(this, tr("OptiTrack"), error);
    });

    auto* wii = new QGroupBox(tr("WiiMote"), page);
    auto* wiiColumn = new QVBoxLayout(wii);
    auto* find = new QPushButton(tr("Find WiiMotes"), wii);
    find->setToolTip(
        tr("Looks for WiiMotes (057e:0306, 057e:0330) on hidraw; pair them over Bluetooth first"));
    wiimoteStatus_ = new QLabel(tr("none"), wii);
    wiimoteStatus_->setWordWrap(true);
    wiiColumn->addWidget(find);
    wiiColumn->addWidget(wiimoteStatus_);
    // Which buttons draw (Paint) and grasp (Tongs); saved with the settings.
    auto* mapping = new QFormLayout;
    drawButton_ = new QComboBox(wii);
    graspButton_ = new QComboBox(wii);
    const std::pair<quint32, QString> wiiButtons[] = {
        {input::wiimote::A, tr("A")},      {input::wiimote::B, tr("B (trigger)")},
        {input::wiimote::One, tr("1")},    {input::wiimote::Two, tr("2")},
        {input::wiimote::Plus, tr("+")},   {input::wiimote::Minus, tr("−")},
        {input::wiimote::Home, tr("Home")}};
    for (QComboBox* box : {drawButton_, graspButton_})
        for (const auto& [mask, text] : wiiButtons)
            box->addItem(text, mask);
    mapping->addRow(tr("Draw with:"), drawButton_);
    mapping->addRow(tr("Grasp with:"), graspButton_);
    wiiColumn->addLayout(mapping);
    QSettings stored;
    setButtons(
        stored.value(QStringLiteral("input/drawButton"), quint32(input::wiimote::A)).toUInt(),
        stored.value(QStringLiteral("input/graspButton"), quint32(input::wiimote::B)).toUInt());
    for (QComboBox* box : {drawButton_, graspButton_}) {
        connect(box, &QComboBox::activated, this, [this] {
            QSettings().setValue(QStringLiteral("input/drawButton"), drawButton());
            QSettings().setValue(QStringLiteral("input/graspButton"), graspButton());
            emit buttonMappingChanged(drawButton(), graspButton());
        });
    }
    column->addWidget(wii);
    connect(find, &QPushButton::clicked, this, &DevicesDock::findWiiMotes);

    auto* spaceMouse = new QPushButton(tr("Find 3D Mouse"), page);
    spaceMouse->setToolTip(tr("A 3Dconnexion SpaceMouse as a 6-DOF cursor (\"spacemouse\")"));
    column->addWidget(spaceMouse);
    connect(spaceMouse, &QPushButton::clicked, this, [this, spaceMouse] {
        auto* device = new input::SpaceMouseDevice(input::makeHidapiTransport());
        if (!device->connectFirst()) {
            delete device;
            spaceMouse->setText(tr("Find 3D Mouse (none found)"));
            return;
        }
        hub_.addSource(device);
        spaceMouse->setText(tr("3D mouse connected"));
        spaceMouse->setEnabled(false);
    });

    cursors_ = new QTableWidget(0, 5, page);
    cursors_->setObjectName(QStringLiteral("CursorTable"));
    cursors_->setHorizontalHeaderLabels(
        {tr("Cursor"), tr("Tracked"), tr("Position (mm)"), tr("Actions"), tr("Rate (Hz)")});
    cursors_->verticalHeader()->hide();
    cursors_->horizontalHeader()->setSectionResizeMode(2, QHeaderView::Stretch);
    cursors_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    column->addWidget(cursors_, 1);

    auto* buttons = new QHBoxLayout;
    auto* calibrate = new QPushButton(tr("Calibrate…"), page);
    calibrate->setToolTip(tr("Map tracking space (Motive: metres, Y up) to the scene (mm, Z up)"));
    record_ = new QPushButton(tr("Record…"), page);
    record_->setToolTip(
        tr("Record every cursor update to a file (File → Replay Input plays it back)"));
    buttons->addWidget(calibrate);
    buttons->addWidget(record_);
    column->addLayout(buttons);
    connect(calibrate, &QPushButton::clicked, this, &DevicesDock::calibrate);
    connect(record_, &QPushButton::clicked, this, [this] {
        if (recorder_ && recorder_->isRecording()) {
            stopRecording();
            return;
        }
        const QString path = QFileDialog::getSaveFileName(
            this, tr("Record Input"), QString(), tr("Cursor recordings (*.cursors.jsonl)"));
        QString error;
        if (!path.isEmpty() && !startRecording(path, &error))
            QMessageBox::warning(this, tr("Record Input"), error);
    });
    // In a scroll area: a short window keeps its size and the panel scrolls.
    auto* scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidget(page);
    setWidget(scroll);

    // Saved calibrations (per cursor) come back.
    QSettings settings;
    const QJsonObject saved =
        QJsonDocument::fromJson(settings.value(QStringLiteral("input/calibrations")).toByteArray())
            .object();
    for (auto it = saved.begin(); it != saved.end(); ++it) {
        input::CursorCalibration calibration;
        if (calibration.fromJson(it.value().toObject()))
            hub_.setCalibration(it.key(), calibration);
    }

    refresh_ = new QTimer(this);
    refresh_->setInterval(250);
    connect(refresh_, &QTimer::timeout, this, &DevicesDock::refresh);
    refresh_->start();
}

DevicesDock::~DevicesDock() = default;

quint32 DevicesDock::drawButton() const {
    return drawButton_->currentData().toUInt();
}
quint32 DevicesDock::graspButton() const {
    return graspButton_->currentData().toUInt();
}

void DevicesDock::setButtons(quint32 draw, quint32 grasp) {
    const int d = drawButton_->findData(draw);
    const int g = graspButton_->findData(grasp);
    drawButton_->setCurrentIndex(d >= 0 ? d : 0);
    graspButton_->setCurrentIndex(g >= 0 ? g : 1);
    emit buttonMappingChanged(drawButton(), graspButton());
}

bool DevicesDock::connectNatNet(const QString& address, quint16 port, QString* error) {
    QHostAddress host;
    if (!host.setAddress(address)) {
        *error = tr("'%1' is not an IP address (e.g. 127.0.0.1 or 192.168.1.20)").arg(address);
        return false;
    }
    disconnectNatNet();
    natnetSource_ = new input::NatNetCursorSource;
    natnetSource_->mapRigidBodyId(1, QStringLiteral("right hand"));
    natnetSource_->mapRigidBodyId(2, QStringLiteral("left hand"));
    hub_.addSource(natnetSource_);
    natnet_ = &natnetSource_->client();
    input::NatNetClient::Options options;
    options.server = host;
    options.commandPort = port;
    if (!natnet_->start(options)) {
        *error =
            tr("cannot connect to %1:%2: %3").arg(address).arg(port).arg(natnet_->errorString());
        disconnectNatNet();
        return false;
    }
    connect_->setText(tr("Disconnect"));
    refresh();
    return true;
}

void DevicesDock::disconnectNatNet() {
    if (natnetSource_) {
        natnet_->stop(); // the source marks its cursors invalid: strokes in progress end cleanly
        hub_.removeSource(natnetSource_);
        natnetSource_ = nullptr;
        natnet_ = nullptr;
    }
    connect_->setText(tr("Connect"));
    natnetStatus_->setText(tr("not connected"));
}

bool DevicesDock::replay(const QString& path, double speed, QString* error) {
    auto* source = new input::ReplayCursorSource;
    if (!source->load(path, error)) {
        delete source;
        return false;
    }
    hub_.addSource(source);
    connect(source, &input::ReplayCursorSource::finished, this,
            [this, source] { hub_.removeSource(source); });
    source->start(speed);
    return true;
}

bool DevicesDock::startRecording(const QString& path, QString* error) {
    if (!recorder_)
        recorder_ = new input::CursorRecorder(&hub_, this);
    if (!recorder_->start(path, error))
        return false;
    record_->setText(tr("Stop Recording"));
    return true;
}

void DevicesDock::stopRecording() {
    if (recorder_)
        recorder_->stop();
    record_->setText(tr("Record…"));
}

void DevicesDock::rumble(const QString& cursorName) {
    for (input::WiiMoteDevice* device : wiimotes_)
        if (device->cursorName() == cursorName)
            device->rumble(150);
}

void DevicesDock::findWiiMotes() {
    const QStringList hands = {QStringLiteral("right hand"), QStringLiteral("left hand")};
    int found = 0;
    for (const QString& hand : hands) {
        bool taken = false;
        for (input::WiiMoteDevice* d : wiimotes_)
            taken = taken || d->cursorName() == hand;
        if (taken)
            continue;
        if (!addWiiMote(input::makeHidapiTransport(), hand))
            break;
        ++found;
    }
    if (wiimotes_.isEmpty())
        wiimoteStatus_->setText(tr("No WiiMote found. Pair it over Bluetooth (press 1+2) and make "
                                   "/dev/hidraw* readable (see docs/INPUT.md for the udev rule)."));
    refresh();
}

input::WiiMoteDevice* DevicesDock::addWiiMote(std::unique_ptr<input::HidTransport> transport,
                                              const QString& hand) {
    auto* device = new input::WiiMoteDevice(std::move(transport), hand);
    if (!device->connectFirst()) {
        delete device;
        return nullptr;
    }
    device->setLeds(hand == QStringLiteral("right hand") ? 0x10
                                                         : 0x20); // LED 1: right hand, LED 2: left
    device->setHotPlug(true);
    hub_.addSource(device);
    wiimotes_.append(device);
    connect(device, &input::WiiMoteDevice::disconnected, this, &DevicesDock::refresh);
    connect(device, &input::WiiMoteDevice::connected, this, &DevicesDock::refresh);
    refresh();
    return device;
}

void DevicesDock::calibrate() {
    const QStringList names = hub_.cursorNames();
    const QString cursor = names.isEmpty() ? QStringLiteral("right hand") : names.front();
    input::CursorCalibration c = hub_.calibration(cursor);
    QDialog dialog(this);
    dialog.setWindowTitle(tr("Calibrate “%1”").arg(cursor));
    auto* form = new QFormLayout(&dialog);
    QDoubleSpinBox* origin[3];
    for (int i = 0; i < 3; ++i) {
        origin[i] = new QDoubleSpinBox(&dialog);
        origin[i]->setRange(-1e6, 1e6);
        origin[i]->setDecimals(4);
        origin[i]->setValue(c.origin[i]);
        form->addRow(tr("Origin %1 (tracking units):").arg(QChar('x' + i)), origin[i]);
    }
    auto* scale = new QDoubleSpinBox(&dialog);
    scale->setRange(1e-6, 1e6);
    scale->setDecimals(4);
    scale->setValue(c.scale);
    scale->setSuffix(tr(" mm per unit"));
    form->addRow(tr("Scale:"), scale);
    auto* yUp = new QCheckBox(tr("Tracking space is Y-up (Motive's default)"), &dialog);
    yUp->setChecked(!c.axes.isIdentity());
    form->addRow(yUp);
    auto* box = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    form->addRow(box);
    connect(box, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(box, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    if (dialog.exec() != QDialog::Accepted)
        return;
    c.axes = yUp->isChecked() ? input::CursorCalibration::optiTrackYUpMetres().axes
                              : Eigen::Matrix3d::Identity();
    c.origin = Eigen::Vector3d(origin[0]->value(), origin[1]->value(), origin[2]->value());
    c.scale = scale->value();
    hub_.setCalibration(cursor, c);
    QSettings settings;
    QJsonObject saved =
        QJsonDocument::fromJson(settings.value(QStringLiteral("input/calibrations")).toByteArray())
            .object();
    saved.insert(cursor, c.toJson());
    settings.setValue(QStringLiteral("input/calibrations"),
                      QJsonDocument(saved).toJson(QJsonDocument::Compact));
}

QString DevicesDock::natNetStatusText() const {
    if (!natnet_)
        return tr("not connected");
    using State = input::NatNetClient::State;
    const qint64 silentMs = natnet_->msSinceLastFrame();
    QString state;
    if (natnet_->state() == State::Connected && !natnet_->isStale())
        state = tr("connected · NatNet %1 · %2 Hz")
                    .arg(natnet_->server().natnetVersion.toString())
                    .arg(natnet_->frameRateHz(), 0, 'f', 0);
    else if (natnet_->state() == State::Connected || natnet_->framesDecoded() > 0)
        // The server stopped sending frames (or went away): say so, and for how long.
        state = tr("no data for %1 s%2")
                    .arg(double(silentMs) / 1000.0, 0, 'f', 1)
                    .arg(natnet_->state() == State::Connected ? QString() : tr(" · reconnecting…"));
    else
        state = tr("connecting…");
    QString text = tr("%1 · %2 frames · %3 dropped")
                       .arg(state)
                       .arg(natnet_->framesDecoded())
                       .arg(natnet_->packetsDropped());
    if (natnet_->packetsDropped() > 0)
        text += tr(" (last: %1)")
                    .arg(QString::fromLatin1(input::natnet::toString(natnet_->lastDropReason())));
    return text;
}

void DevicesDock::refresh() {
    natnetStatus_->setText(natNetStatusText());
    if (!wiimotes_.isEmpty()) {
        QStringList lines;
        for (input::WiiMoteDevice* d : wiimotes_)
            lines << (d->state() == input::WiiMoteDevice::State::Connected
                          ? tr("%1: battery %2 %").arg(d->cursorName()).arg(d->batteryLevel())
                          : tr("%1: disconnected (waiting for it to come back)")
                                .arg(d->cursorName()));
        wiimoteStatus_->setText(lines.join(QLatin1Char('\n')));
    }
    const QStringList names = hub_.cursorNames();
    cursors_->setRowCount(int(names.size()));
    for (int row = 0; row < names.size(); ++row) {
        const auto state = hub_.state(names[row]);
        if (!state)
            continue;
        const QStringList values = {names[row], state->valid ? tr("yes") : tr("no"),
                                    QStringLiteral("%1, %2, %3")
                                        .arg(state->position.x(), 0, 'f', 1)
                                        .arg(state->position.y(), 0, 'f', 1)
                                        .arg(state->position.z(), 0, 'f', 1),
                                    hub_.heldActions(names[row]).join(QStringLiteral(", ")),
                                    QString::number(hub_.updateRateHz(names[row]), 'f', 0)};
        for (int col = 0; col < values.size(); ++col) {
            QTableWidgetItem* item = cursors_->item(row, col);
            if (!item) {
                item = new QTableWidgetItem;
                cursors_->setItem(row, col, item);
            }
            item->setText(values[col]);
        }
    }
}

} // namespace app
