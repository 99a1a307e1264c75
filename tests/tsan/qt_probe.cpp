// Probe for docs/testing.md: is ThreadSanitizer trustworthy over this Qt?
//
// The serial backend's pattern in 80 lines, with nothing of the backend itself: a
// worker on a QThread pops commands from cranelab::SpscRing (release/acquire
// indices, correct by construction and clean under TSan with std::thread) when a
// QSocketNotifier on an eventfd fires; the main thread pushes. Run under TSan:
//   qt_tsan_probe            no child process
//   qt_tsan_probe --spawn    first starts /bin/true with QProcess, as the HAL tests
//                            start cranelab-emulator
// With --spawn, GCC 12's TSan reports a race on every pop (spsc_ring.h, our code),
// because Qt 6.4's QProcess starts children with clone(CLONE_VM | CLONE_VFORK),
// which TSan does not intercept. Without it, TSan still reports Qt's own queued
// invocations (QSlotObject, QMetaCallEvent) and QThread::wait(): Qt synchronises
// them with futex-based QMutex, which TSan cannot see.
#include <sys/eventfd.h>
#include <unistd.h>

#include <QCoreApplication>
#include <QProcess>
#include <QSocketNotifier>
#include <QThread>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <thread>

#include "runtime/spsc_ring.h"

namespace {

struct Command {
  std::uint32_t sequence = 0;
  std::int16_t duty = 0;
};

struct Shared {
  cranelab::SpscRing<Command> ring{64};
  int fd = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  std::atomic<bool> pending{false};
  std::atomic<std::uint64_t> sum{0};
};

class Worker : public QObject {
 public:
  explicit Worker(Shared* shared) : shared_(shared) {}
  void start() {
    notifier_ = new QSocketNotifier(shared_->fd, QSocketNotifier::Read, this);
    connect(notifier_, &QSocketNotifier::activated, this, &Worker::wake);
  }
  void wake() {
    std::uint64_t value = 0;
    [[maybe_unused]] const ssize_t n = ::read(shared_->fd, &value, sizeof value);
    shared_->pending.store(false);
    Command c;
    while (shared_->ring.pop(&c)) shared_->sum.fetch_add(c.sequence, std::memory_order_relaxed);
  }
  void stop() {
    delete notifier_;
    notifier_ = nullptr;
    QThread::currentThread()->quit();
  }

 private:
  Shared* shared_;
  QSocketNotifier* notifier_ = nullptr;
};

}  // namespace

int main(int argc, char** argv) {
  const bool spawn = argc > 1 && std::strcmp(argv[1], "--spawn") == 0;
  QCoreApplication app(argc, argv);
  if (spawn) {
    QProcess child;
    child.start("/bin/true", {});
    child.waitForFinished(5000);
  }
  Shared shared;
  QThread thread;
  auto* worker = new Worker(&shared);
  worker->moveToThread(&thread);
  thread.start();
  QMetaObject::invokeMethod(worker, &Worker::start, Qt::QueuedConnection);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  for (std::uint32_t i = 0; i < 1000; ++i) {
    if (shared.ring.push(Command{i, 1}) && !shared.pending.exchange(true)) {
      const std::uint64_t one = 1;
      [[maybe_unused]] const ssize_t n = ::write(shared.fd, &one, sizeof one);
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  QMetaObject::invokeMethod(worker, &Worker::stop, Qt::QueuedConnection);
  thread.wait();
  delete worker;
  std::printf("qt_tsan_probe%s: popped sum %llu\n", spawn ? " --spawn" : "",
              static_cast<unsigned long long>(shared.sum.load()));
  return 0;
}
