#pragma once
// One step of the control loop, without threads or timing (ControlLoop adds those):
//   read -> estimate -> integrate -> parameters -> commands -> control
//        -> emergency stop -> safety -> write
// and, on a simulator with the ghost crane switched on (ghost_run.h), the ghost's advance
// right after the read and its control law after the write. Pushes requested from other
// threads (requestSwingImpulse) are handed to the simulator and the ghost first, so both
// cranes take them in the same step.
//
// Parameters are taken after the estimate so that a controller switch sees the
// current state (bumpless hand-over), but before any control output of the step.
// Commands are taken before the control law, so a start drives in the same step;
// the command word is looked at once more just before the safety check, for an
// emergency stop only, so that one posted at any time before then zeroes this very
// step's duty.
//
// The controller's own state z (the ISMC's integral of e_a, ...) is integrated with the
// trapezoidal rule over the last measured step: z += dt/2 (z'(t_k-1) + z'(t_k)),
// second-order accurate like the plant's RK4 in the offline simulation. A simulated
// backend with ideal sensing integrates it instead, with its plant in the same RK4 step
// (ControllerStateIntegration), so the loop then agrees with `cranelab simulate` step
// for step. Either way, an entry whose
// axis (ControllerInfo::state_axis) had its outward duty cut by a travel limit is paused
// (conditional integration: no wind-up against a limit).
//
// Every registered controller has an instance here, made at construction; a switch or
// a gain change configure()s one in the loop without allocation. A switch while
// driving is bumpless: the incoming controller starts from its bumplessState() for the
// outgoing force, and whatever force difference remains is added and ramped out
// linearly over LoopConfig::switch_transfer_s.
//
// A new set-point plans a new move of the ReferenceGenerator from the measured position
// (step or S-curve, shaped or not: RuntimeParameters::trajectory).
//
// write() is called every step, with zero duty whenever the drives are off, so the
// simulator advances in lock-step and a device's command watchdog stays fed.
// Everything here runs in the loop thread: no locks, no allocation, no logging.
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "dynamics/actuator.h"
#include "experiment/experiment_sequencer.h"
#include "runtime/controller_state_integration.h"
#include "runtime/ghost_run.h"
#include "runtime/hardware_interface.h"
#include "runtime/loop_config.h"
#include "runtime/loop_status.h"
#include "runtime/safety_supervisor.h"
#include "runtime/state_estimator.h"

namespace cranelab {

/// Bits of the command word other threads post to the loop.
enum LoopCommand : std::uint32_t {
  kCommandStart = 1u << 0,            ///< idle -> activate drives, control on
  kCommandStop = 1u << 1,             ///< running -> ramp the duty to zero, then drives off
  kCommandReset = 1u << 2,            ///< clear a fault/e-stop latch, reset integral and estimator
  kCommandEmergencyStop = 1u << 3,    ///< zero duty in this step, latched until reset
  kCommandClearStatistics = 1u << 4,  ///< handled by ControlLoop
};

class SimulatedHardware;

class LoopCore final : private ExperimentTarget {
 public:
  LoopCore(HardwareInterface& hw, const LoopConfig& config, const RuntimeParameters& initial);
  LoopCore(const LoopCore&) = delete;
  LoopCore& operator=(const LoopCore&) = delete;

  /// Any thread (an atomic): the experiment from the next step on.
  void setExperiment(ExperimentSequencer* experiment) {
    experiment_.store(experiment, std::memory_order_release);
  }
  /// Any thread: whether this loop has a ghost crane (only a simulated backend has one).
  bool ghostAvailable() const { return ghost_ != nullptr; }
  /// Any thread: the ghost's settings (prepared: ControlLoop::setGhost) from the next step.
  void postGhost(const GhostSettings& prepared) { ghost_settings_.write(prepared); }
  GhostSettings ghostSettings() const { return ghost_settings_.latest(); }
  /// Any thread: a push on the simulated payload's swing (SimulatedHardware), and on the
  /// ghost's, at the next step. Nothing on a real crane.
  void requestSwingImpulse(Coord axis, double delta_rad_per_s);
  /// Before the first step: the sensor watchdog starts at loop time t_s.
  void begin(double t_s);
  /// One step at loop time t_s, dt_s after the previous one. Returns the command bits taken.
  std::uint32_t step(double t_s, double dt_s, ParameterExchange& parameters,
                     std::atomic<std::uint32_t>& commands);
  /// After the last step: zero duty and drives off if they were on.
  void end(double t_s, double dt_s);

  LoopState state() const;
  /// The step just run (step number and period are ControlLoop's to fill in).
  const TelemetrySample& sample() const { return sample_; }
  /// State, fault, detail, controller and parameter version of the last step.
  void fillStatus(LoopStatus* status) const;

 private:
  enum class Mode { kIdle, kRunning, kStopping };
  bool controlling() const { return mode_ != Mode::kIdle && drives_active_; }

  void readSensors(double t_s, double dt_s);
  void estimate(double dt_s);
  void integrate(double t_s, double dt_s);
  /// After the write: who integrates z over the coming interval.
  void handOverIntegration();
  void applyParameters(const RuntimeParameters& next, double t_s);
  void switchController(const ControllerSettings& next, double t_s);
  Vec2 transferForce(double t_s) const;
  Vec2 controlDemand(double t_s);
  void handleCommands(std::uint32_t bits, double t_s);
  void startDrives(double t_s);
  void resetLatches(double t_s);
  void writeDuty(double t_s, double dt_s, const Vec2& duty);
  void finishStep(double t_s, const SafetyVerdict& verdict);
  void deactivateDrives();
  double rampFactor(double t_s) const;
  /// A fresh frame arrived within the sensor timeout (telemetry's `fresh`).
  bool measured() const;
  void raise(FaultCode code, const char* detail = "");
  /// The experiment's turn in a step: after the commands, before the control law.
  void runExperiment(ExperimentSequencer& experiment, double t_s);
  void startControllerAfresh(double t_s);
  void restoreSimulatedPlant(const ExperimentSequencer& experiment);
  // ExperimentTarget: what an experiment's steps do to this loop.
  void selectController(const ControllerSettings& settings, double t_s) override;
  double planMove(const Vec2& target, const TrajectoryConfig& trajectory, double t_s) override;
  Vec2 moveTarget() const override { return setpoint_; }
  void pushPayload(Coord axis, double rate_rad_s) override;
  void setPayloadMassScale(double scale) override;
  void setFriction(bool on) override;
  /// The pushes posted since the last step, to the simulator and the ghost.
  void forwardPushes();
  void controlGhost(double t_s);

  HardwareInterface& hw_;
  /// The backend integrates z with its plant (ideal-sensing simulator), or nullptr.
  ControllerStateIntegration* const co_integration_;
  const double stop_ramp_s_;
  const VelocitySource* const velocity_source_;
  const double switch_transfer_s_;
  std::atomic<ExperimentSequencer*> experiment_;
  SimulatedHardware* const simulated_;  ///< the backend's simulation, or nullptr
  std::unique_ptr<PlantModel> nominal_;
  Actuators actuators_;
  std::vector<std::unique_ptr<Controller>> controllers_;  ///< one per registry entry
  Controller* controller_ = nullptr;                      ///< the one in command
  ControllerSettings settings_;                           ///< what controller_ runs with
  ControllerStateVector z_ = ControllerStateVector::Zero();
  ControllerStateVector previous_rate_ = ControllerStateVector::Zero();  ///< for the trapezoid
  Vec2 transfer_offset_ = Vec2::Zero();  ///< force difference at the last switch
  double transfer_started_t_s_ = 0.0;
  ReferenceGenerator reference_;
  Vec2 setpoint_;
  std::uint64_t parameter_version_ = 0;
  StateEstimator estimator_;
  SafetySupervisor supervisor_;

  Mode mode_ = Mode::kIdle;
  bool drives_active_ = false;
  bool have_position_ = false;  ///< a fresh frame has arrived since begin()/reset
  bool start_pending_ = false;  ///< start requested before the first position
  /// LoopConfig::start_at_launch: a batch run, whose drives come on once (a start posted
  /// after its end must not drive the crane again).
  const bool single_run_ = false;
  std::uint32_t runs_started_ = 0;
  bool plant_changed_ = false;  ///< an experiment changed the simulated payload or friction
  double stop_started_t_s_ = 0.0;
  std::uint8_t inhibited_ = 0;  ///< TravelInhibit bits of the previous step

  SensorFrame frame_;
  Vec4 measured_q_ = Vec4::Zero();  ///< latest fresh positions (what safety checks)
  double since_fresh_s_ = 1e9;      ///< loop time since the last fresh frame
  bool restart_estimator_ = false;  ///< a fresh frame after more than one timeout
  CraneState estimate_;             ///< what the controller uses
  TelemetrySample sample_;
  char fault_detail_[LoopStatus::kDetailSize] = {};

  /// The ghost crane: made (allocating) with the loop on a simulated backend, else none.
  std::unique_ptr<GhostRun> ghost_;
  RealtimeExchange<GhostSettings> ghost_settings_{GhostSettings{}};
  std::atomic<double> push_alpha_{0.0};  ///< posted pushes not yet forwarded [rad/s]
  std::atomic<double> push_beta_{0.0};
};

}  // namespace cranelab
