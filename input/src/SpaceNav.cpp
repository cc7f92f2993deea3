// SpaceNav: the spacenavd connection (libspnav, when built with it) and its scripted double.
#include "input/SpaceNav.h"

#ifdef STRINGSCULPT_HAVE_SPNAV
#include <cerrno>
#include <spnav.h>
#include <sys/socket.h>
#endif

namespace input {

SpaceNavConnection::~SpaceNavConnection() = default;

bool ScriptedSpaceNavConnection::open() {
    if (!daemonRunning) {
        error_ = QStringLiteral("spacenavd is not running");
        return false;
    }
    open_ = true;
    return true;
}

int ScriptedSpaceNavConnection::poll(SpaceNavEvent& event) {
    if (!open_)
        return -1;
    if (events.empty()) {
        if (goneWhenDrained) {
            open_ = false;
            error_ = QStringLiteral("spacenavd went away");
            return -1;
        }
        return 0;
    }
    event = events.front();
    events.pop_front();
    return 1;
}

namespace {

#ifdef STRINGSCULPT_HAVE_SPNAV
class SpacenavdConnection final : public SpaceNavConnection {
public:
    ~SpacenavdConnection() override { close(); }
    bool open() override {
        close();
        if (spnav_open() == -1) {
            error_ = QStringLiteral("spacenavd is not running (no daemon at %1)")
                         .arg(qEnvironmentVariableIsSet("SPNAV_SOCKET")
                                  ? qEnvironmentVariable("SPNAV_SOCKET")
                                  : QStringLiteral("/var/run/spnav.sock"));
            return false;
        }
        spnav_client_name("StringSculpt");
        open_ = true;
        return true;
    }
    void close() override {
        if (open_)
            spnav_close();
        open_ = false;
    }
    bool isOpen() const override { return open_; }
    int poll(SpaceNavEvent& event) override {
        if (!open_)
            return -1;
        spnav_event ev;
        while (const int type = spnav_poll_event(&ev)) {
            if (type == SPNAV_EVENT_MOTION) {
                event = SpaceNavEvent::motion({ev.motion.x, ev.motion.y, ev.motion.z},
                                              {ev.motion.rx, ev.motion.ry, ev.motion.rz});
                return 1;
            }
            if (type == SPNAV_EVENT_BUTTON) {
                event = SpaceNavEvent::buttonEvent(ev.button.bnum, ev.button.press != 0);
                return 1;
            }
            // device and configuration events: nothing to do
        }
        // Nothing pending: is the daemon still there? (EOF on its socket: it went away.)
        char c = 0;
        const ssize_t n = ::recv(spnav_fd(), &c, 1, MSG_PEEK | MSG_DONTWAIT);
        if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
            close();
            error_ = QStringLiteral("spacenavd went away");
            return -1;
        }
        return 0;
    }
    QString lastError() const override { return error_; }

private:
    bool open_ = false;
    QString error_;
};
#else
class SpacenavdConnection final : public SpaceNavConnection {
public:
    bool open() override { return false; }
    void close() override {}
    bool isOpen() const override { return false; }
    int poll(SpaceNavEvent&) override { return -1; }
    QString lastError() const override {
        return QStringLiteral("built without libspnav (install libspnav-dev)");
    }
};
#endif

} // namespace

std::unique_ptr<SpaceNavConnection> makeSpacenavdConnection() {
    return std::make_unique<SpacenavdConnection>();
}

} // namespace input
