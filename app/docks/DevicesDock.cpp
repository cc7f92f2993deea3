// The devices panel (see DevicesDock.h).
#include "DevicesDock.h"

#include "DeviceServices.h"
#include "HeadTrackedView.h"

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

DevicesDock::DevicesDock(DeviceServices& devices, QWidget* parent)
    : QDockWidget(tr("Devices"), parent), devices_(devices), hub_(devices.cursors()) {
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
    mode_ = new QComboBox(optitrack);
    mode_->setObjectName(QStringLiteral("NatNetMode"));
    mode_->addItem(tr("Auto (as the server says)"), QStringLiteral("auto"));
    mode_->addItem(tr("Multicast"), QStringLiteral("multicast"));
    mode_->addItem(tr("Unicast"), QStringLiteral("unicast"));
    mode_->setToolTip(tr("How frames arrive: Motive streams multicast (239.255.42.99, port 1511) "
                         "by default; Auto joins whatever the server announces"));
    connect_ = new QPushButton(tr("Connect"), optitrack);
    natnetStatus_ = new QLabel(tr("not connected"), optitrack);
    natnetStatus_->setWordWrap(true);
    form->addRow(tr("Server:"), server_);
    form->addRow(tr("Command port:"), port_);
    form->addRow(tr("Stream:"), mode_);
    form->addRow(connect_);
    form->addRow(natnetStatus_);
    column->addWidget(optitrack);
    connect(connect_, &QPushButton::clicked, this, &DevicesDock::toggleNatNet);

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
    showButtons();
    for (QComboBox* box : {drawButton_, graspButton_}) {
        connect(box, &QComboBox::activated, this, [this] {
            devices_.setButtons(drawButton_->currentData().toUInt(),
                                graspButton_->currentData().toUInt());
        });
    }
    connect(&devices_, &DeviceServices::buttonMappingChanged, this, &DevicesDock::showButtons);
    column->addWidget(wii);
    connect(find, &QPushButton::clicked, this, &DevicesDock::findWiiMotes);

    spaceMouse_ = new QPushButton(tr("Find 3D Mouse"), page);
    spaceMouse_->setToolTip(tr("A 3Dconnexion SpaceMouse as a 6-DOF cursor (\"spacemouse\")"));
    column->addWidget(spaceMouse_);
    connect(spaceMouse_, &QPushButton::clicked, this, &DevicesDock::findSpaceMouse);

    column->addWidget(makeHeadTrackingGroup(page));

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
    connect(record_, &QPushButton::clicked, this, &DevicesDock::toggleRecording);
    // In a scroll area: a short window keeps its size and the panel scrolls.
    auto* scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidget(page);
    setWidget(scroll);

    connect(&devices_, &DeviceServices::devicesChanged, this, &DevicesDock::refresh);

    refresh_ = new QTimer(this);
    refresh_->setInterval(250);
    connect(refresh_, &QTimer::timeout, this, &DevicesDock::refresh);
    refresh_->start();
}

DevicesDock::~DevicesDock() = default;

QGroupBox* DevicesDock::makeHeadTrackingGroup(QWidget* page) {
    HeadTrackedView& head = devices_.headTracking();
    auto* group = new QGroupBox(tr("Head tracking"), page);
    group->setObjectName(QStringLiteral("HeadTrackingGroup"));
    group->setToolTip(tr("A tracked head drives the active view as a window onto the room: the "
                         "sculpture stays put behind the screen as you move (fish-tank VR)"));
    auto* form = new QFormLayout(group);
    headCursor_ = new QComboBox(group);
    headCursor_->setObjectName(QStringLiteral("HeadCursor"));
    headCursor_->setToolTip(tr("The cursor (a tracked rigid body) that is the viewer's head"));
    form->addRow(tr("Head:"), headCursor_);
    const QString cornerNames[3] = {tr("Lower left:"), tr("Lower right:"), tr("Upper left:")};
    for (int c = 0; c < 3; ++c) {
        auto* row = new QHBoxLayout;
        for (int i = 0; i < 3; ++i) {
            auto* box = new QDoubleSpinBox(group);
            box->setRange(-1e6, 1e6);
            box->setDecimals(1);
            box->setSuffix(tr(" mm"));
            box->setKeyboardTracking(false);
            box->setToolTip(tr("The screen's corner, %1 (scene mm)").arg(QChar('x' + i)));
            corners_[c][i] = box;
            row->addWidget(box);
            connect(box, &QDoubleSpinBox::editingFinished, this, &DevicesDock::applyScreenFields);
        }
        form->addRow(cornerNames[c], row);
    }
    auto* capture = new QHBoxLayout;
    captureWhich_ = new QComboBox(group);
    for (const QString& name : cornerNames)
        captureWhich_->addItem(QString(name).remove(QLatin1Char(':')));
    auto* captureButton = new QPushButton(tr("Capture Corner"), group);
    captureButton->setToolTip(tr("Sets the chosen corner to where the tracked pointer (\"right "
                                 "hand\") is now: hold its tip on the screen's corner"));
    capture->addWidget(captureWhich_);
    capture->addWidget(captureButton);
    form->addRow(capture);
    connect(captureButton, &QPushButton::clicked, this, &DevicesDock::captureCorner);
    eyeDistance_ = new QDoubleSpinBox(group);
    eyeDistance_->setRange(0, 200);
    eyeDistance_->setDecimals(1);
    eyeDistance_->setSuffix(tr(" mm"));
    eyeDistance_->setKeyboardTracking(false);
    eyeDistance_->setToolTip(tr("Between the pupils; each eye gets its own frustum in stereo"));
    form->addRow(tr("Eye distance:"), eyeDistance_);
    headOn_ = new QCheckBox(tr("Head-tracked view"), group);
    headOn_->setObjectName(QStringLiteral("HeadTrackingOn"));
    form->addRow(headOn_);
    headStatus_ = new QLabel(group);
    headStatus_->setWordWrap(true);
    form->addRow(headStatus_);

    connect(headCursor_, &QComboBox::activated, this, [this] {
        devices_.headTracking().setHeadCursor(headCursor_->currentData().toString());
    });
    connect(eyeDistance_, &QDoubleSpinBox::valueChanged, this,
            [this](double mm) { devices_.headTracking().setEyeDistance(mm); });
    connect(headOn_, &QCheckBox::toggled, this, [this](bool on) {
        QString error;
        if (!devices_.headTracking().setEnabled(on, &error)) {
            const QSignalBlocker block(headOn_);
            headOn_->setChecked(false);
            headError_ = error;
            headStatus_->setText(error);
        }
    });
    connect(&head, &HeadTrackedView::changed, this, [this] {
        headError_.clear();
        showHeadTracking();
    });
    showHeadTracking();
    return group;
}

void DevicesDock::showHeadTracking() {
    const HeadTrackedView& head = devices_.headTracking();
    {
        QStringList names = hub_.cursorNames();
        if (!head.headCursor().isEmpty() && !names.contains(head.headCursor()))
            names.append(head.headCursor());
        if (!names.contains(QStringLiteral("head")))
            names.append(QStringLiteral("head"));
        QStringList shown;
        for (int i = 1; i < headCursor_->count(); ++i)
            shown << headCursor_->itemData(i).toString();
        const QSignalBlocker block(headCursor_);
        if (shown != names || headCursor_->count() == 0) {
            headCursor_->clear();
            headCursor_->addItem(tr("(none)"), QString());
            for (const QString& name : names)
                headCursor_->addItem(name, name);
        }
        const int index = headCursor_->findData(head.headCursor());
        headCursor_->setCurrentIndex(index >= 0 ? index : 0);
    }
    const Eigen::Vector3d* points[3] = {&head.screen().lowerLeft, &head.screen().lowerRight,
                                        &head.screen().upperLeft};
    for (int c = 0; c < 3; ++c)
        for (int i = 0; i < 3; ++i) {
            if (corners_[c][i]->hasFocus())
                continue; // being typed in
            const QSignalBlocker block(corners_[c][i]);
            corners_[c][i]->setValue((*points[c])[i]);
        }
    {
        const QSignalBlocker block(eyeDistance_);
        eyeDistance_->setValue(head.eyeDistance());
    }
    {
        const QSignalBlocker block(headOn_);
        headOn_->setChecked(head.isEnabled());
    }
    headStatus_->setText(headError_.isEmpty() ? head.statusText() : headError_);
}

void DevicesDock::applyScreenFields() {
    input::headtracking::PhysicalScreen screen;
    Eigen::Vector3d* points[3] = {&screen.lowerLeft, &screen.lowerRight, &screen.upperLeft};
    for (int c = 0; c < 3; ++c)
        for (int i = 0; i < 3; ++i)
            (*points[c])[i] = corners_[c][i]->value();
    const input::headtracking::PhysicalScreen& now = devices_.headTracking().screen();
    if (screen.lowerLeft == now.lowerLeft && screen.lowerRight == now.lowerRight &&
        screen.upperLeft == now.upperLeft)
        return;
    QString error;
    if (!devices_.headTracking().setScreen(screen, &error)) {
        headError_ = error;
        headStatus_->setText(error);
    } // the fields keep what was typed; the screen is unchanged
}

void DevicesDock::captureCorner() {
    QString error;
    const auto corner = HeadTrackedView::Corner(captureWhich_->currentIndex());
    if (!devices_.headTracking().captureCorner(corner, QStringLiteral("right hand"), &error))
        headError_ = error;
    else if (!devices_.headTracking().screen().isValid())
        headError_ = tr("Corner captured; the three do not make a rectangle yet.");
    showHeadTracking();
}

void DevicesDock::showButtons() {
    const int d = drawButton_->findData(devices_.drawButton());
    const int g = graspButton_->findData(devices_.graspButton());
    drawButton_->setCurrentIndex(d >= 0 ? d : 0);
    graspButton_->setCurrentIndex(g >= 0 ? g : 1);
}

void DevicesDock::toggleNatNet() {
    if (devices_.natNet()) {
        devices_.disconnectNatNet();
        return;
    }
    QString error;
    if (!devices_.connectNatNet(server_->text(), quint16(port_->value()), &error,
                                mode_->currentData().toString()))
        QMessageBox::warning(this, tr("OptiTrack"), error);
}

void DevicesDock::findWiiMotes() {
    devices_.findWiiMotes();
    if (devices_.wiiMotes().isEmpty())
        wiimoteStatus_->setText(tr("No WiiMote found. Pair it over Bluetooth (press 1+2) and make "
                                   "/dev/hidraw* readable (see docs/INPUT.md for the udev rule)."));
    refresh();
}

void DevicesDock::findSpaceMouse() {
    if (!devices_.findSpaceMouse())
        spaceMouse_->setText(tr("Find 3D Mouse (none found)"));
    refresh();
}

void DevicesDock::toggleRecording() {
    if (devices_.isRecording()) {
        devices_.stopRecording();
        return;
    }
    const QString path = QFileDialog::getSaveFileName(this, tr("Record Input"), QString(),
                                                      tr("Cursor recordings (*.cursors.jsonl)"));
    QString error;
    if (!path.isEmpty() && !devices_.startRecording(path, &error))
        QMessageBox::warning(this, tr("Record Input"), error);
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
    devices_.saveCalibration(cursor);
}

void DevicesDock::refresh() {
    natnetStatus_->setText(devices_.natNetStatusText());
    connect_->setText(devices_.natNet() ? tr("Disconnect") : tr("Connect"));
    record_->setText(devices_.isRecording() ? tr("Stop Recording") : tr("Record…"));
    if (devices_.spaceMouseConnected()) {
        spaceMouse_->setText(tr("3D mouse connected"));
        spaceMouse_->setEnabled(false);
    }
    if (!devices_.wiiMotes().isEmpty()) {
        QStringList lines;
        for (input::WiiMoteDevice* d : devices_.wiiMotes())
            lines << (d->state() == input::WiiMoteDevice::State::Connected
                          ? tr("%1: battery %2 %").arg(d->cursorName()).arg(d->batteryLevel())
                          : tr("%1: disconnected (waiting for it to come back)")
                                .arg(d->cursorName()));
        wiimoteStatus_->setText(lines.join(QLatin1Char('\n')));
    }
    showHeadTracking();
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
