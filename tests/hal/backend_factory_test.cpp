// hal's backend factory: a backend by URI, and a clear error for a bad one.
#include "factory/backend_factory.h"

#include <gtest/gtest.h>

#include "factory/backend_uri.h"
#include "runtime/simulated_hardware.h"
#include "serial/serial_backend.h"

namespace cranelab::hal {
namespace {

TEST(BackendUri, ParsesTheSimulatorAndSerialPorts) {
  std::string error;
  const auto sim = parseBackendUri("sim", &error);
  ASSERT_TRUE(sim.has_value()) << error;
  EXPECT_TRUE(sim->simulated());
  EXPECT_EQ(sim->text(), "sim");
  const auto serial = parseBackendUri("serial:/dev/ttyACM0", &error);
  ASSERT_TRUE(serial.has_value()) << error;
  EXPECT_FALSE(serial->simulated());
  EXPECT_EQ(serial->path, "/dev/ttyACM0");
  EXPECT_EQ(serial->text(), "serial:/dev/ttyACM0");
}

TEST(BackendUri, ABadUriIsNamedWithTheExpectedForms) {
  for (const char* bad : {"", "serial:", "usb:3", "SIM", "simulator", "/dev/ttyACM0"}) {
    std::string error;
    EXPECT_FALSE(parseBackendUri(bad, &error).has_value()) << bad;
    EXPECT_NE(error.find(std::string("'") + bad + "'"), std::string::npos) << error;
    EXPECT_NE(error.find("expected sim or serial:PATH"), std::string::npos) << error;
  }
  std::string error;
  parseBackendUri("serial:", &error);
  EXPECT_NE(error.find("no serial port path"), std::string::npos) << error;
}

TEST(BackendFactory, SimIsTheSimulatedCraneOfTheContext) {
  BackendContext context;
  context.simulator.initial.q[kX] = 0.123;
  std::string error;
  const auto backend = makeBackend("sim", context, &error);
  ASSERT_NE(backend, nullptr) << error;
  EXPECT_EQ(backend->name(), "simulator");
  SimulatedHardware* simulated = simulatedHardware(backend.get());
  ASSERT_NE(simulated, nullptr);
  ASSERT_TRUE(backend->configure().ok());
  EXPECT_DOUBLE_EQ(simulated->trueState().q[kX], 0.123);
  EXPECT_EQ(linkDescription(*backend), "");
  EXPECT_EQ(linkTimingText(*backend), "") << "the simulator has no command stream to time";
}

TEST(BackendFactory, SerialPathIsASerialBackendWithoutSimulatorExtras) {
  std::string error;
  const auto backend = makeBackend("serial:/dev/ttyACM9", {}, &error);
  ASSERT_NE(backend, nullptr) << error;
  EXPECT_EQ(backend->name(), "serial:/dev/ttyACM9");
  EXPECT_EQ(simulatedHardware(backend.get()), nullptr);
  // Not yet configured: nothing written, nothing timed (a run against a device prints the
  // figures: tests/e2e/serial_e2e_test.sh).
  EXPECT_EQ(
      linkTimingText(*backend),
      "0 commands written by the loop's thread, gaps p50 0 us, p99 0 us, max 0 us; 0 dropped");
}

TEST(BackendFactory, TheSerialStaleErrorComesNoEarlierThanTheLoopsSensorTimeout) {
  std::string error;
  BackendContext context;
  for (const auto& [sensor_timeout_s, stale_s] :
       {std::pair{0.0, 0.1}, std::pair{0.02, 0.1}, std::pair{0.25, 0.25}, std::pair{1.0, 1.0}}) {
    context.sensor_timeout_s = sensor_timeout_s;
    const auto backend = makeBackend("serial:/dev/ttyACM9", context, &error);
    const auto* serial = dynamic_cast<const SerialBackend*>(backend.get());
    ASSERT_NE(serial, nullptr) << error;
    EXPECT_DOUBLE_EQ(serial->staleTimeout(), stale_s) << sensor_timeout_s;
  }
}

TEST(BackendFactory, ABadUriMakesNoBackendAndSaysWhy) {
  std::string error;
  EXPECT_EQ(makeBackend("udp:10.0.0.2", {}, &error), nullptr);
  EXPECT_EQ(error,
            "unknown backend 'udp:10.0.0.2': expected sim or serial:PATH (e.g. "
            "serial:/dev/ttyACM0)");
}

}  // namespace
}  // namespace cranelab::hal
