// sanitizer_canary: proves the sanitizer run of `scripts/test --sanitize` can fail. Each mode
// commits one fault in project code, inside a Qt GUI application (so the xcb platform plugin and
// the no-op dlclose of keep_loaded.cpp are in play), and ctest passes only if the sanitizer reports
// it: a suppression or option that swallowed project faults would turn these tests red.
//   sanitizer_canary leak|heap-overflow|signed-overflow|data-race   commits the fault (data-race:
//       two threads write one int unlocked, for the ThreadSanitizer build of scripts/test --tsan)
//   sanitizer_canary --expect MODE REPORT   runs the mode as a child process (the sanitizer aborts
//       it, which ctest would count as a crash) and exits 0 only if the child did not end cleanly
//       and its output holds REPORT
#include <QCoreApplication>
#include <QGuiApplication>
#include <QProcess>

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>

namespace {

[[gnu::noipa]] void leakOneBlock() {
    char* volatile block = static_cast<char*>(std::malloc(4096));
    block[0] = 1; // never freed, and no pointer to it survives this frame
}

[[gnu::noipa]] void scrubStack() {
    volatile char scratch[16384];
    for (char& c : const_cast<char(&)[16384]>(scratch))
        c = 0;
}

[[gnu::noipa]] int readPastTheEnd(int index) {
    int* volatile numbers = new int[8];
    const int value = numbers[index];
    delete[] numbers;
    return value;
}

[[gnu::noipa]] int addOne(int x) {
    return x + 1;
}

// ThreadSanitizer's canary (scripts/test --tsan): two threads add to one plain int, no lock.
int sharedCounter = 0;

[[gnu::noipa]] void addToTheCounter() {
    for (int i = 0; i < 1000; ++i)
        sharedCounter = sharedCounter + 1;
}

[[gnu::noipa]] int raceOnACounter() {
    std::thread a(addToTheCounter);
    std::thread b(addToTheCounter);
    a.join();
    b.join();
    return sharedCounter;
}

} // namespace

int expect(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    QProcess child;
    child.setProcessChannelMode(QProcess::MergedChannels);
    child.start(QCoreApplication::applicationFilePath(), {QString::fromLocal8Bit(argv[2])});
    const bool finished = child.waitForFinished(100'000);
    const QByteArray output = child.readAll();
    std::fwrite(output.constData(), 1, size_t(output.size()), stdout);
    const bool cleanExit = child.exitStatus() == QProcess::NormalExit && child.exitCode() == 0;
    const bool reported = output.contains(argv[3]);
    std::printf("\ncanary %s: %s\n", argv[2],
                !finished   ? "did not finish"
                : cleanExit ? "ended cleanly: the fault went unreported"
                : reported  ? "caught"
                            : "failed without the expected report");
    return finished && !cleanExit && reported ? 0 : 1;
}

int main(int argc, char** argv) {
    if (argc == 4 && std::strcmp(argv[1], "--expect") == 0)
        return expect(argc, argv);
    const char* mode = argc > 1 ? argv[1] : "";
    int result = 0;
    {
        QGuiApplication app(argc, argv);
        if (std::strcmp(mode, "leak") == 0) {
            leakOneBlock();
            scrubStack();
        } else if (std::strcmp(mode, "heap-overflow") == 0) {
            result = readPastTheEnd(argc + 6); // 8: one past the end
        } else if (std::strcmp(mode, "signed-overflow") == 0) {
            volatile int largest = INT_MAX;
            result = addOne(largest);
        } else if (std::strcmp(mode, "data-race") == 0) {
            result = raceOnACounter();
        } else {
            std::fprintf(stderr,
                         "usage: sanitizer_canary leak|heap-overflow|signed-overflow|data-race\n");
            return 2;
        }
    }
    std::printf("canary %s done (%d)\n", mode, result);
    return 0;
}
