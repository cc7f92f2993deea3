// DevicesDock: the tracked input devices — OptiTrack over NatNet (server, connect, version,
// frames, dropped packets), WiiMotes (find, state, battery), the live values of every 3D cursor
// with its update rate, the calibration from tracking space to the scene, and recording and
// replaying the cursor stream (for tests and classroom demonstrations). A view of the session's
// DeviceServices: the panel owns no device, it shows their state and calls the services.
#pragma once

#include <QDockWidget>

#include <memory>

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QTimer;

namespace input {
class CursorHub;
} // namespace input

namespace app {

class DeviceServices;

class DevicesDock : public QDockWidget {
    Q_OBJECT
public:
    DevicesDock(DeviceServices& devices, QWidget* parent = nullptr);
    ~DevicesDock() override;

    QTableWidget* cursorTable() const { return cursors_; }
    void refresh();
    QLabel* natNetStatusLabel() const { return natnetStatus_; }
    QLabel* wiiMoteStatusLabel() const { return wiimoteStatus_; }

private:
    void toggleNatNet();
    void findWiiMotes();
    void findSpaceMouse();
    void toggleRecording();
    void calibrate();
    void showButtons();

    DeviceServices& devices_;
    input::CursorHub& hub_;
    QLineEdit* server_;
    QSpinBox* port_;
    QComboBox* mode_;
    QPushButton* connect_;
    QLabel* natnetStatus_;
    QLabel* wiimoteStatus_;
    QPushButton* spaceMouse_;
    QPushButton* record_;
    QComboBox* drawButton_;
    QComboBox* graspButton_;
    QTableWidget* cursors_;
    QTimer* refresh_;
};

} // namespace app
