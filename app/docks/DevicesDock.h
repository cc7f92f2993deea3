// DevicesDock: the tracked input devices — OptiTrack over NatNet (server, connect, version,
// frames, dropped packets), WiiMotes (find, state, battery), the live values of every 3D cursor
// with its update rate, the calibration from tracking space to the scene, and recording and
// replaying the cursor stream (for tests and classroom demonstrations), and head-tracked viewing
// (the head's cursor, the physical screen's corners, the eye distance, on/off). A view of the
// session's DeviceServices: the panel owns no device, it shows their state and calls the services.
#pragma once

#include <QDockWidget>

#include <memory>

class QCheckBox;
class QComboBox;
class QKeySequenceEdit;
class QDoubleSpinBox;
class QGroupBox;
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
    QCheckBox* headTrackingToggle() const { return headOn_; }
    QLabel* headTrackingStatusLabel() const { return headStatus_; }
    /// Every streamed rigid body: name, id, tracked, mean marker error (mm), rate (Hz), cursor.
    QTableWidget* bodyTable() const { return bodies_; }
    /// The drop-down assigning a body to a tracked cursor ("right hand", "left hand", "head").
    QComboBox* bodyChooser(const QString& cursor) const;
    /// Why an assigned cursor gets no pose ("right hand: body 'Hand_R' not in the stream").
    QLabel* bodyProblemLabel() const { return bodyProblems_; }
    QLabel* calibrationStatusLabel() const { return calibrationStatus_; }

private:
    void toggleNatNet();
    void findWiiMotes();
    void findSpaceMouse();
    void toggleRecording();
    void calibrate();
    void showButtons();
    QGroupBox* makeHeadTrackingGroup(QWidget* page);
    QGroupBox* makeTriggerGroup(QWidget* page);
    QGroupBox* makeCalibrationGroup(QWidget* page);
    void showBodies();
    void showTriggers();
    void applyGestures();
    QString calibrationCursor() const;
    void showHeadTracking();
    void applyScreenFields();
    void captureCorner();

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
    QTableWidget* bodies_;
    QList<QComboBox*> bodyChoosers_; ///< one per DeviceServices::trackedCursors()
    QLabel* bodyProblems_;
    QComboBox* triggerCursor_;
    QKeySequenceEdit* triggerKey_;
    QPushButton* strokeToggle_;
    QCheckBox* dwellOn_;
    QDoubleSpinBox* dwellRadius_;
    QDoubleSpinBox* dwellTime_;
    QCheckBox* pinchOn_;
    QComboBox* pinchWith_;
    QDoubleSpinBox* pinchDistance_;
    QLabel* triggerStatus_;
    QComboBox* calibrationCursor_;
    QLabel* calibrationStatus_;
    QComboBox* headCursor_;
    QDoubleSpinBox* corners_[3][3]; ///< lower left, lower right, upper left × x, y, z (mm)
    QComboBox* captureWhich_;
    QDoubleSpinBox* eyeDistance_;
    QCheckBox* headOn_;
    QLabel* headStatus_;
    QString headError_; ///< the last refusal, shown until head tracking changes
    QTimer* refresh_;
};

} // namespace app
