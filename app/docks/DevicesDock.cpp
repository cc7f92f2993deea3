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

#include <QAbstractItemView>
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
#include <QKeySequenceEdit>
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
    // Every body the server streams, and which one each cursor follows (by Motive's name,
    // falling back to the id; remembered per server).
    bodies_ = new QTableWidget(0, 6, optitrack);
    bodies_->setObjectName(QStringLiteral("RigidBodyTable"));
    bodies_->setHorizontalHeaderLabels(
        {tr("Name"), tr("Id"), tr("Tracked"), tr("Error (mm)"), tr("Rate (Hz)"), tr("Cursor")});
    bodies_->verticalHeader()->hide();
    bodies_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    bodies_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    bodies_->setMinimumHeight(90);
    bodies_->setToolTip(tr("The rigid bodies the server streams (Motive's names and ids)"));
    form->addRow(bodies_);
    for (const QString& cursor : DeviceServices::trackedCursors()) {
        auto* chooser = new QComboBox(optitrack);
        chooser->setObjectName(QStringLiteral("BodyFor ") + cursor);
        chooser->setToolTip(tr("The rigid body that drives the “%1” cursor").arg(cursor));
        chooser->setProperty("trackedCursor", cursor);
        form->addRow(tr("%1:").arg(cursor), chooser);
        bodyChoosers_.append(chooser);
        connect(chooser, &QComboBox::activated, this, [this, chooser] {
            const QStringList ref = chooser->currentData().toStringList();
            if (ref.size() == 2)
                devices_.assignBody(chooser->property("trackedCursor").toString(),
                                    {ref[0], ref[1].toInt()});
            showBodies();
        });
    }
    bodyProblems_ = new QLabel(optitrack);
    bodyProblems_->setObjectName(QStringLiteral("BodyProblems"));
    bodyProblems_->setWordWrap(true);
    form->addRow(bodyProblems_);
    column->addWidget(optitrack);
    connect(connect_, &QPushButton::clicked, this, &DevicesDock::toggleNatNet);
    connect(&devices_, &DeviceServices::bodiesChanged, this, &DevicesDock::showBodies);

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
    column->addWidget(makeTriggerGroup(page));
    column->addWidget(makeCalibrationGroup(page));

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
    record_ = new QPushButton(tr("Record…"), page);
    record_->setToolTip(
        tr("Record every cursor update to a file (File → Replay Input plays it back)"));
    buttons->addWidget(record_);
    column->addLayout(buttons);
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

QComboBox* DevicesDock::bodyChooser(const QString& cursor) const {
    for (QComboBox* chooser : bodyChoosers_)
        if (chooser->property("trackedCursor").toString() == cursor)
            return chooser;
    return nullptr;
}

QGroupBox* DevicesDock::makeTriggerGroup(QWidget* page) {
    auto* group = new QGroupBox(tr("Strokes and grasps"), page);
    group->setObjectName(QStringLiteral("TriggerGroup"));
    group->setToolTip(tr("What starts and ends a stroke (Paint) or a grasp (Tongs) of a tracked "
                         "hand besides the WiiMote's buttons"));
    auto* form = new QFormLayout(group);
    triggerCursor_ = new QComboBox(group);
    triggerCursor_->setObjectName(QStringLiteral("TriggerCursor"));
    for (const QString& cursor : DeviceServices::trackedCursors())
        triggerCursor_->addItem(cursor, cursor);
    form->addRow(tr("Hand:"), triggerCursor_);
    triggerKey_ = new QKeySequenceEdit(group);
    triggerKey_->setObjectName(QStringLiteral("TriggerKey"));
    triggerKey_->setToolTip(tr("Hold this key (a USB foot switch sends a key) to draw or grasp; "
                               "click and press the key to change it"));
    form->addRow(tr("Hold key:"), triggerKey_);
    strokeToggle_ = new QPushButton(tr("Stroke on/off"), group);
    strokeToggle_->setObjectName(QStringLiteral("StrokeToggle"));
    strokeToggle_->setCheckable(true);
    strokeToggle_->setToolTip(tr("On: the hand draws (Paint) or holds (Tongs) until turned off"));
    form->addRow(strokeToggle_);
    auto* dwellRow = new QHBoxLayout;
    dwellOn_ = new QCheckBox(tr("Dwell"), group);
    dwellOn_->setObjectName(QStringLiteral("DwellOn"));
    dwellOn_->setToolTip(tr("Holding the hand still starts a stroke; holding still again ends it"));
    dwellRadius_ = new QDoubleSpinBox(group);
    dwellRadius_->setRange(1, 200);
    dwellRadius_->setDecimals(0);
    dwellRadius_->setSuffix(tr(" mm"));
    dwellRadius_->setToolTip(tr("Still means within this radius"));
    dwellTime_ = new QDoubleSpinBox(group);
    dwellTime_->setRange(0.2, 10);
    dwellTime_->setDecimals(1);
    dwellTime_->setSingleStep(0.1);
    dwellTime_->setSuffix(tr(" s"));
    dwellTime_->setToolTip(tr("… for this long"));
    dwellRow->addWidget(dwellOn_);
    dwellRow->addWidget(dwellRadius_);
    dwellRow->addWidget(dwellTime_);
    form->addRow(dwellRow);
    auto* pinchRow = new QHBoxLayout;
    pinchOn_ = new QCheckBox(tr("Pinch with"), group);
    pinchOn_->setObjectName(QStringLiteral("PinchOn"));
    pinchOn_->setToolTip(tr("Bringing two tracked bodies together holds the stroke or grasp"));
    pinchWith_ = new QComboBox(group);
    for (const QString& cursor : DeviceServices::trackedCursors())
        pinchWith_->addItem(cursor, cursor);
    pinchDistance_ = new QDoubleSpinBox(group);
    pinchDistance_->setRange(5, 500);
    pinchDistance_->setDecimals(0);
    pinchDistance_->setSuffix(tr(" mm"));
    pinchDistance_->setToolTip(tr("Closer than this is pressed"));
    pinchRow->addWidget(pinchOn_);
    pinchRow->addWidget(pinchWith_);
    pinchRow->addWidget(pinchDistance_);
    form->addRow(pinchRow);
    triggerStatus_ = new QLabel(group);
    triggerStatus_->setWordWrap(true);
    form->addRow(triggerStatus_);

    connect(triggerCursor_, &QComboBox::activated, this,
            [this] { devices_.setTriggerCursor(triggerCursor_->currentData().toString()); });
    connect(triggerKey_, &QKeySequenceEdit::editingFinished, this, [this] {
        const QKeySequence keys = triggerKey_->keySequence();
        if (!keys.isEmpty())
            devices_.setTriggerKey(keys[0].key());
        showTriggers();
    });
    connect(strokeToggle_, &QPushButton::clicked, this, [this](bool on) {
        devices_.setStrokeToggle(on);
        showTriggers();
    });
    for (QCheckBox* box : {dwellOn_, pinchOn_})
        connect(box, &QCheckBox::clicked, this, &DevicesDock::applyGestures);
    for (QDoubleSpinBox* box : {dwellRadius_, dwellTime_, pinchDistance_}) {
        box->setKeyboardTracking(false);
        connect(box, &QDoubleSpinBox::valueChanged, this, &DevicesDock::applyGestures);
    }
    connect(pinchWith_, &QComboBox::activated, this, &DevicesDock::applyGestures);
    connect(&devices_, &DeviceServices::triggersChanged, this, &DevicesDock::showTriggers);
    showTriggers();
    return group;
}

void DevicesDock::applyGestures() {
    DeviceServices::GestureSettings g = devices_.gestures();
    g.dwell = dwellOn_->isChecked();
    g.dwellSettings.radiusMm = dwellRadius_->value();
    g.dwellSettings.holdS = dwellTime_->value();
    g.pinch = pinchOn_->isChecked();
    g.pinchWith = pinchWith_->currentData().toString();
    g.pinchSettings.pressMm = pinchDistance_->value();
    g.pinchSettings.releaseMm = pinchDistance_->value() * 1.5;
    QString error;
    if (!devices_.setGestures(g, &error))
        triggerStatus_->setText(error);
}

void DevicesDock::showTriggers() {
    {
        const QSignalBlocker block(triggerCursor_);
        const int i = triggerCursor_->findData(devices_.triggerCursor());
        if (i < 0)
            triggerCursor_->addItem(devices_.triggerCursor(), devices_.triggerCursor());
        triggerCursor_->setCurrentIndex(triggerCursor_->findData(devices_.triggerCursor()));
    }
    if (!triggerKey_->hasFocus()) {
        const QSignalBlocker block(triggerKey_);
        triggerKey_->setKeySequence(QKeySequence(devices_.triggerKey()));
    }
    {
        const QSignalBlocker block(strokeToggle_);
        strokeToggle_->setChecked(devices_.strokeToggle());
    }
    const DeviceServices::GestureSettings& g = devices_.gestures();
    for (auto [box, value] : {std::pair{dwellRadius_, g.dwellSettings.radiusMm},
                              std::pair{dwellTime_, g.dwellSettings.holdS},
                              std::pair{pinchDistance_, g.pinchSettings.pressMm}}) {
        if (box->hasFocus())
            continue;
        const QSignalBlocker block(box);
        box->setValue(value);
    }
    {
        const QSignalBlocker a(dwellOn_), b(pinchOn_), c(pinchWith_);
        dwellOn_->setChecked(g.dwell);
        pinchOn_->setChecked(g.pinch);
        const int i = pinchWith_->findData(g.pinchWith);
        pinchWith_->setCurrentIndex(i >= 0 ? i : 1);
    }
    QString status = tr("Hold %1, or a WiiMote button, to draw (Paint) or grasp (Tongs).")
                         .arg(QKeySequence(devices_.triggerKey()).toString());
    const double still = devices_.dwellStillSeconds();
    if (g.dwell && still > 0.2)
        status += tr(" Still for %1 s of %2 s.").arg(still, 0, 'f', 1).arg(g.dwellSettings.holdS);
    triggerStatus_->setText(status);
}

QGroupBox* DevicesDock::makeCalibrationGroup(QWidget* page) {
    auto* group = new QGroupBox(tr("Calibration"), page);
    group->setObjectName(QStringLiteral("CalibrationGroup"));
    group->setToolTip(tr("Map tracking space (Motive: metres, Y up) to the scene (mm, Z up)"));
    auto* form = new QFormLayout(group);
    calibrationCursor_ = new QComboBox(group);
    calibrationCursor_->setObjectName(QStringLiteral("CalibrationCursor"));
    for (const QString& cursor : DeviceServices::trackedCursors())
        calibrationCursor_->addItem(cursor, cursor);
    form->addRow(tr("Cursor:"), calibrationCursor_);
    auto* origin = new QPushButton(tr("Set Origin Here"), group);
    origin->setObjectName(QStringLiteral("SetOriginHere"));
    origin->setToolTip(tr("The cursor's tip, where it is now, becomes the scene's origin"));
    form->addRow(origin);
    auto* three = new QHBoxLayout;
    const QString names[3] = {tr("Origin"), tr("+X"), tr("+Y")};
    for (int k = 0; k < 3; ++k) {
        auto* capture = new QPushButton(names[k], group);
        capture->setObjectName(QStringLiteral("CaptureAlignment%1").arg(k));
        capture->setToolTip(tr("Three-point alignment: hold the tip at the scene's origin, then "
                               "on its +x axis, then anywhere on the +y side, and press each"));
        three->addWidget(capture);
        connect(capture, &QPushButton::clicked, this, [this, k] {
            QString error;
            const QString cursor = calibrationCursor();
            if (!devices_.captureAlignmentPoint(cursor, k, &error))
                calibrationStatus_->setText(error);
            else if (devices_.alignmentPointsCaptured(cursor) == std::array<bool, 3>{})
                calibrationStatus_->setText(tr("“%1” aligned with the three points.").arg(cursor));
            else
                calibrationStatus_->setText(tr("Point captured."));
        });
    }
    form->addRow(tr("Align:"), three);
    auto* calibrate = new QPushButton(tr("Calibrate…"), group);
    calibrate->setToolTip(tr("Type the origin, scale and axes"));
    form->addRow(calibrate);
    calibrationStatus_ = new QLabel(group);
    calibrationStatus_->setWordWrap(true);
    form->addRow(calibrationStatus_);
    connect(calibrate, &QPushButton::clicked, this, &DevicesDock::calibrate);
    connect(origin, &QPushButton::clicked, this, [this] {
        QString error;
        const QString cursor = calibrationCursor();
        calibrationStatus_->setText(devices_.setOriginHere(cursor, &error)
                                        ? tr("The origin is where “%1” is now.").arg(cursor)
                                        : error);
    });
    return group;
}

QString DevicesDock::calibrationCursor() const {
    return calibrationCursor_->currentData().toString();
}

void DevicesDock::showBodies() {
    const QList<input::NatNetCursorSource::BodyInfo> bodies = devices_.natNetBodies();
    bodies_->setRowCount(int(bodies.size()));
    for (int row = 0; row < bodies.size(); ++row) {
        const auto& b = bodies[row];
        const QStringList values = {b.name.isEmpty() ? tr("(unnamed)") : b.name,
                                    QString::number(b.id),
                                    !b.inStream ? tr("not streamed")
                                    : b.tracked ? tr("yes")
                                                : tr("no"),
                                    QString::number(double(b.meanError) * 1000.0, 'f', 2),
                                    QString::number(b.rateHz, 'f', 0),
                                    b.cursor};
        for (int col = 0; col < values.size(); ++col) {
            QTableWidgetItem* item = bodies_->item(row, col);
            if (!item) {
                item = new QTableWidgetItem;
                bodies_->setItem(row, col, item);
            }
            item->setText(values[col]);
        }
    }
    QStringList problems;
    for (QComboBox* chooser : std::as_const(bodyChoosers_)) {
        const QString cursor = chooser->property("trackedCursor").toString();
        const input::NatNetCursorSource::BodyRef ref = devices_.assignedBody(cursor);
        // Items: none, every body by name (else id), and the assignment when it is not streamed.
        // The one shown is the body the assignment resolves to: its name, else its id.
        QList<QPair<QString, QStringList>> items{{tr("(none)"), {QString(), QStringLiteral("-1")}}};
        int resolved = -1;
        for (int i = 0; i < bodies.size(); ++i)
            if (!ref.name.isEmpty() && bodies[i].name == ref.name)
                resolved = i;
        for (int i = 0; i < bodies.size() && resolved < 0; ++i)
            if (bodies[i].id == ref.id)
                resolved = i;
        for (const auto& b : bodies)
            items.append(
                {b.name.isEmpty() ? tr("body %1").arg(b.id) : tr("%1 (%2)").arg(b.name).arg(b.id),
                 {b.name, QString::number(b.id)}});
        int index = ref.isNull() ? 0 : resolved + 1;
        if (!ref.isNull() && resolved < 0) {
            items.append(
                {(!ref.name.isEmpty() ? tr("'%1'").arg(ref.name) : tr("body %1").arg(ref.id)) +
                     tr(" (not in the stream)"),
                 {ref.name, QString::number(ref.id)}});
            index = int(items.size()) - 1;
        }
        QStringList shown, wanted;
        for (int i = 0; i < chooser->count(); ++i)
            shown << chooser->itemText(i);
        for (const auto& item : items)
            wanted << item.first;
        if (!chooser->view()->isVisible()) {
            const QSignalBlocker block(chooser);
            if (shown != wanted) {
                chooser->clear();
                for (const auto& item : items)
                    chooser->addItem(item.first, item.second);
            }
            chooser->setCurrentIndex(index);
        }
        const QString problem = devices_.cursorProblem(cursor);
        if (!problem.isEmpty() && !ref.isNull())
            problems << problem;
    }
    bodyProblems_->setText(problems.join(QLatin1Char('\n')));
    bodyProblems_->setVisible(!problems.isEmpty());
}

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
    const QString cursor = calibrationCursor();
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
    showBodies();
    showTriggers();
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
