// SpaceNav: the spacenavd daemon's events, as SpaceMouseDevice reads them when the daemon runs
// (it owns the device then, and hidraw may be closed to others). SpaceNavConnection is what the
// device is written against; makeSpacenavdConnection() is the real one (libspnav over spacenavd's
// UNIX socket, /var/run/spnav.sock or $SPNAV_SOCKET; libspnav stays private) and
// ScriptedSpaceNavConnection the test double.
// Axes: spacenavd reports x right, y up, z away from the user (its default axis mapping);
// toScene() turns that into the scene's x right, y away from the user, z up.
#pragma once

#include <Eigen/Core>
#include <QString>

#include <array>
#include <deque>
#include <memory>

namespace input {

struct SpaceNavEvent {
    enum class Type { Motion, Button };
    Type type = Type::Motion;
    std::array<int, 3> translation{0, 0, 0}; ///< spacenavd axes: x right, y up, z away
    std::array<int, 3> rotation{0, 0, 0};    ///< about those axes
    int button = 0;
    bool pressed = false;

    static SpaceNavEvent motion(std::array<int, 3> t, std::array<int, 3> r) {
        SpaceNavEvent e;
        e.translation = t;
        e.rotation = r;
        return e;
    }
    static SpaceNavEvent buttonEvent(int button, bool pressed) {
        SpaceNavEvent e;
        e.type = Type::Button;
        e.button = button;
        e.pressed = pressed;
        return e;
    }
    /// (x, y, z) of spacenavd -> scene (x right, y away, z up).
    static Eigen::Vector3d toScene(const std::array<int, 3>& v) {
        return Eigen::Vector3d(v[0], v[2], v[1]);
    }
};

class SpaceNavConnection {
public:
    virtual ~SpaceNavConnection();
    /// Connects to the daemon; false (see lastError) when none runs.
    virtual bool open() = 0;
    virtual void close() = 0;
    virtual bool isOpen() const = 0;
    /// One pending event into `event`: 1, 0 when none is pending, -1 when the daemon went away.
    virtual int poll(SpaceNavEvent& event) = 0;
    virtual QString lastError() const = 0;
};

/// libspnav; one per process (libspnav keeps one connection). Without libspnav at build time,
/// open() fails with "built without libspnav".
std::unique_ptr<SpaceNavConnection> makeSpacenavdConnection();

class ScriptedSpaceNavConnection : public SpaceNavConnection {
public:
    bool daemonRunning = true;        ///< open() fails when false
    std::deque<SpaceNavEvent> events; ///< poll() pops these
    bool goneWhenDrained = false;     ///< poll() reports the daemon gone once events is empty

    bool open() override;
    void close() override { open_ = false; }
    bool isOpen() const override { return open_; }
    int poll(SpaceNavEvent& event) override;
    QString lastError() const override { return error_; }

private:
    bool open_ = false;
    QString error_;
};

} // namespace input
