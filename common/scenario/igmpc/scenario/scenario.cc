// SPDX-License-Identifier: Apache-2.0
#include "igmpc/scenario/scenario.h"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include "igmpc/core/angles.h"
#include "igmpc/core/error.h"
#include "igmpc/core/wire_limits.h"
#include "igmpc/planning/geolocation_prediction.h"
#include "igmpc/report/text_escaping.h"
#include "igmpc/scenario/input_file.h"
#include "igmpc/scenario/number_text.h"
#include "igmpc/scenario/scenario.pb.h"

namespace igmpc {
namespace {

namespace pb = igmpc::proto;
using google::protobuf::FieldDescriptor;
using google::protobuf::Message;
using google::protobuf::Reflection;

/// Largest mission length accepted [steps]: far beyond the paper's 1000, small enough that a typo
/// of several extra digits is caught before it runs for days.
constexpr int kMaxSteps = 10'000'000;
/// Largest number of arc sub-points checked per step: what the planner's precomputed arcs hold.
constexpr int kMaxArcSamples = GeolocationPrediction::kMaxArcSamples;

/// An interval a value must lie in ([low, high], or (low, high] with `low_open`) and why, as
/// the message says it. The ranges are where the models and the filters' arithmetic still hold;
/// docs/scenarios.md ("Ranges") derives each.
struct Range {
  double low;
  double high;
  bool low_open;
  const char* why;
};
/// Coordinates and lengths [m]: the world is a flat ENU frame, meaningless beyond the Earth's
/// radius (6.4e6 m); within it squared distances and their inverses stay exact to 1e-9 m.
constexpr Range kCoordinate{-1e7, 1e7, false, "metres of the flat ENU frame"};
constexpr Range kDistance{0.0, 1e7, false, "metres of the flat ENU frame"};
constexpr Range kPositiveDistance{0.0, 1e7, true, "metres of the flat ENU frame"};
/// Standard deviations of lengths [m] (priors, range noise, the ground height): below 1 mm the
/// information 1/sigma^2 outweighs the rest by more than double precision can add to.
constexpr Range kLengthStddev{1e-3, 1e7, false, "a standard deviation in metres"};
/// Standard deviations of measured angles [deg]: below 1e-4 deg one observation's information
/// swamps the prior's; beyond 90 deg a wrapped error is nearly uniform, not Gaussian.
constexpr Range kAngleStddev{1e-4, 90.0, false, "a measured angle's standard deviation"};
/// A heading [deg], which the loader wraps to (-180, 180]: within 1e6 deg (2778 turns) the wrap
/// keeps it to 4e-12 rad; 1e308 deg overflowed as radians and made every pose NaN.
constexpr Range kHeading{-1e6, 1e6, false, "degrees, wrapped to (-180, 180]"};
/// A prior heading's standard deviation [deg]: half a turn is a heading not known at all.
constexpr Range kHeadingStddev{0.0, 180.0, false, "at most half a turn"};
/// The step [s]: one control is held for a whole step.
constexpr Range kStepSeconds{0.0, 1e4, true, "seconds a control is held"};
/// Speeds [m/s]: with the longest step a step stays inside the frame.
constexpr Range kSpeed{0.0, 1e3, true, "metres per second"};
constexpr Range kNoiseScale{0.0, 100.0, false, "a factor on the modelled control noise"};
/// The regulariser of a first ray's information [1/m^2]: at most a prior of 1 mm.
constexpr Range kRegulariser{0.0, 1e6, false, "the information of a 1 mm prior at most"};
/// A target prior's largest standard deviation over its smallest: the prior's condition number
/// (the ratio squared) must leave the smallest eigenvalue of the information matrix, the
/// min_eig objective, its digits: at 1e-7 m against 15 m it came out negative.
constexpr double kMaxPriorStddevRatio = 1e5;
/// Largest heading change of one SPLAM step [deg]: the unicycle's step (eq. 1) is periodic in
/// turn rate x step, so beyond half a turn options alias and the EKF's linearisation about the
/// mean heading (eq. 11) no longer describes the step.
constexpr double kMaxTurnPerStepDeg = 180.0;

/// Keeps the first syntax error protobuf's text parser reports (0-based line and column).
class FirstSyntaxError : public google::protobuf::io::ErrorCollector {
 public:
  void AddError(int line, google::protobuf::io::ColumnNumber column,
                const std::string& message) override {
    if (error_) return;
    // The parser quotes the offending token as it is, and a token may hold a carriage return or
    // a bidirectional override.
    error_ = Error{line, column, report::escapeForTerminal(message)};
    // At the end of the text the parser quotes an empty token ("Expected identifier, got: ").
    if (message.size() >= 5 && message.compare(message.size() - 5, 5, "got: ") == 0) {
      error_->message += "end of file";
    }
  }
  void AddWarning(int, google::protobuf::io::ColumnNumber, const std::string&) override {}

  /// "SOURCE:LINE:COLUMN: message" with 1-based line and column, or nothing.
  std::optional<std::string> format(const std::string& source) const {
    if (!error_) return std::nullopt;
    return source + ":" + std::to_string(error_->line + 1) + ":" +
           std::to_string(error_->column + 1) + ": " + error_->message;
  }

 private:
  struct Error {
    int line;
    int column;
    std::string message;
  };
  std::optional<Error> error_;
};

/// `text` in double quotes with quotes, backslashes, control and bidirectional characters
/// escaped, so a value quoted back to the user can neither break the one-line message nor
/// reorder it on the terminal.
std::string quoted(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    if (c == '"' || c == '\\') escaped += '\\';
    escaped += c;
  }
  // Appended, not "\"" + ... + "\"": GCC 12 warns (-Wrestrict) about the latter at -O3.
  std::string result = "\"";
  result += report::escapeForTerminal(escaped);
  result += '"';
  return result;
}

std::string indexed(const std::string& path, int index) {
  return path + "[" + std::to_string(index) + "]";
}

/// Validates one parsed scenario and builds the core config; every check throws the first
/// problem as ScenarioError "SOURCE: path: expectation, got value".
class ScenarioReader {
 public:
  explicit ScenarioReader(std::string source) : source_(std::move(source)) {}

  Scenario read(const pb::Scenario& file) const {
    requireFinite(file, "");
    const std::string& name = file.name();
    if (name.empty()) fail("name", "must be set (it names the run's output folder)");
    if (name.size() > wire::kMaxNameLength) {
      fail("name",
           "must have at most " + std::to_string(wire::kMaxNameLength) +
               " characters (every heartbeat of the fleet carries it)",
           std::to_string(name.size()));
    }
    for (char c : name) {
      const bool allowed =
          std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '-' || c == '_' || c == '.';
      if (!allowed) {
        fail("name",
             "must use only letters, digits, '-', '_' and '.' (it names the run's output "
             "folder)",
             quoted(name));
      }
    }
    Scenario scenario;
    scenario.source = source_;
    switch (file.mission_case()) {
      case pb::Scenario::kGeolocation:
        scenario.mission = geolocation(file.geolocation(), name);
        break;
      case pb::Scenario::kSplam:
        scenario.mission = splam(file.splam(), name);
        break;
      case pb::Scenario::MISSION_NOT_SET:
        fail("mission", "must be one of geolocation { ... } or splam { ... }", "neither");
    }
    return scenario;
  }

 private:
  [[noreturn]] void fail(const std::string& path, const std::string& expectation) const {
    throw ScenarioError(source_ + ": " + path + ": " + expectation);
  }
  [[noreturn]] void fail(const std::string& path, const std::string& expectation,
                         const std::string& got) const {
    throw ScenarioError(source_ + ": " + path + ": " + expectation + ", got " + got);
  }

  /// Every double anywhere in the file must be finite: NaN or infinity is never a valid input
  /// (unlimited values are expressed by leaving a field out or with an explicit flag).
  void requireFinite(const Message& message, const std::string& prefix) const {
    const Reflection* reflection = message.GetReflection();
    const auto* descriptor = message.GetDescriptor();
    for (int f = 0; f < descriptor->field_count(); ++f) {
      const FieldDescriptor* field = descriptor->field(f);
      const std::string path = prefix.empty() ? field->name() : prefix + "." + field->name();
      if (field->is_repeated()) {
        const int size = reflection->FieldSize(message, field);
        for (int i = 0; i < size; ++i) {
          if (field->cpp_type() == FieldDescriptor::CPPTYPE_DOUBLE) {
            finite(indexed(path, i), reflection->GetRepeatedDouble(message, field, i));
          } else if (field->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) {
            requireFinite(reflection->GetRepeatedMessage(message, field, i), indexed(path, i));
          }
        }
      } else if (field->cpp_type() == FieldDescriptor::CPPTYPE_DOUBLE) {
        finite(path, reflection->GetDouble(message, field));
      } else if (field->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE &&
                 reflection->HasField(message, field)) {
        requireFinite(reflection->GetMessage(message, field), path);
      }
    }
  }

  void finite(const std::string& path, double value) const {
    if (!std::isfinite(value)) fail(path, "must be a finite number", numberText(value));
  }

  double positive(const std::string& path, double value) const {
    if (!(value > 0.0)) fail(path, "must be > 0", numberText(value));
    return value;
  }
  /// value in (low, high) or, with `closed_high`, in (low, high].
  double inRange(const std::string& path, double value, double low, double high,
                 bool closed_high = false) const {
    const bool inside = value > low && (closed_high ? value <= high : value < high);
    if (!inside) {
      fail(path,
           "must be in (" + numberText(low) + ", " + numberText(high) + (closed_high ? "]" : ")"),
           numberText(value));
    }
    return value;
  }
  /// value in `range`.
  double within(const std::string& path, double value, const Range& range) const {
    const bool inside =
        (range.low_open ? value > range.low : value >= range.low) && value <= range.high;
    if (!inside) {
      fail(path,
           std::string("must be in ") + (range.low_open ? "(" : "[") + numberText(range.low) +
               ", " + numberText(range.high) + "] (" + range.why + ")",
           numberText(value));
    }
    return value;
  }
  int integerInRange(const std::string& path, std::int64_t value, std::int64_t low,
                     std::int64_t high) const {
    if (value < low || value > high) {
      fail(path, "must be in [" + std::to_string(low) + ", " + std::to_string(high) + "]",
           std::to_string(value));
    }
    return static_cast<int>(value);
  }

  /// A step's observations and the fused estimate carry every target: no more than the wire's
  /// bound, or the mission could run in one process but not as a fleet.
  void atMostWireTargets(const std::string& path, int count) const {
    if (static_cast<std::size_t>(count) > wire::kMaxTargets) {
      fail(path,
           "must list at most " + std::to_string(wire::kMaxTargets) +
               " (what one sample of the fleet carries)",
           std::to_string(count));
    }
  }

  WorkingArea area(const std::string& path, bool present, const pb::WorkingArea& file) const {
    if (!present) fail(path, "must be set (min_x, min_y, max_x, max_y in metres)");
    within(path + ".min_x", file.min_x(), kCoordinate);
    within(path + ".min_y", file.min_y(), kCoordinate);
    within(path + ".max_x", file.max_x(), kCoordinate);
    within(path + ".max_y", file.max_y(), kCoordinate);
    if (!(file.min_x() < file.max_x())) {
      fail(path + ".max_x", "must be > min_x (" + numberText(file.min_x()) + ")",
           numberText(file.max_x()));
    }
    if (!(file.min_y() < file.max_y())) {
      fail(path + ".max_y", "must be > min_y (" + numberText(file.min_y()) + ")",
           numberText(file.max_y()));
    }
    WorkingArea area;
    area.min_corner = {file.min_x(), file.min_y()};
    area.max_corner = {file.max_x(), file.max_y()};
    return area;
  }

  void insideArea(const std::string& path, const WorkingArea& area, double x, double y) const {
    if (!area.contains(Eigen::Vector2d(x, y))) {
      fail(path,
           "must be inside the working area [" + numberText(area.min_corner.x()) + ", " +
               numberText(area.max_corner.x()) + "] x [" + numberText(area.min_corner.y()) + ", " +
               numberText(area.max_corner.y()) + "]",
           "(" + numberText(x) + ", " + numberText(y) + ")");
    }
  }

  /// Ids must be >= 0 and unique within their list; `seen` maps id -> index of first use.
  template <typename Entry>
  int uniqueId(const std::string& list_path, int index, const Entry& entry,
               std::map<int, int>* seen) const {
    const std::string path = indexed(list_path, index) + ".id";
    if (!entry.has_id()) fail(path, "must be set");
    const int id = entry.id();
    if (id < 0) fail(path, "must be >= 0", std::to_string(id));
    const auto [it, inserted] = seen->emplace(id, index);
    if (!inserted) {
      fail(path, "must be unique (" + indexed(list_path, it->second) + " has it too)",
           std::to_string(id));
    }
    return id;
  }

  /// A list of options [deg] that must be non-empty, free of repeats and within [-limit, limit]
  /// (no limit if `limit` is infinite). Returns them in radians.
  template <typename List>
  std::vector<double> optionsInRadians(const std::string& path, const List& degrees, double limit,
                                       const std::string& limit_name) const {
    if (degrees.empty()) fail(path, "must list at least one option", "none");
    std::vector<double> radians;
    for (int i = 0; i < degrees.size(); ++i) {
      const double option = degrees[i];
      if (std::isfinite(limit) && !(std::abs(option) <= limit)) {
        fail(indexed(path, i),
             "must be in [" + numberText(-limit) + ", " + numberText(limit) + "] (" + limit_name +
                 ")",
             numberText(option));
      }
      for (int j = 0; j < i; ++j) {
        if (degrees[j] == option) {
          fail(indexed(path, i), "must differ from " + indexed(path, j), numberText(option));
        }
      }
      radians.push_back(degreesToRadians(option));
    }
    return radians;
  }

  PlannerSettings planner(const std::string& path, const pb::Planner& file, bool refinable) const {
    PlannerSettings settings;
    if (file.has_strategy()) {
      try {
        settings.strategy = parseStrategy(file.strategy());
      } catch (const InvalidArgument&) {
        fail(path + ".strategy", "must be mpc, greedy, fixed or random", quoted(file.strategy()));
      }
    }
    if (file.has_horizon())
      settings.horizon = integerInRange(path + ".horizon", file.horizon(), 1, 12);
    if (file.has_max_doublings()) {
      settings.max_doublings = integerInRange(path + ".max_doublings", file.max_doublings(), 0, 8);
    }
    if (file.has_refine()) {
      if (file.refine() == "ipopt") {
        if (!refinable) {
          fail(path + ".refine", "must be none (only geolocation plans can be refined)",
               "\"ipopt\"");
        }
        settings.refine = true;
      } else if (file.refine() == "none") {
        settings.refine = false;
      } else {
        fail(path + ".refine", "must be ipopt or none", quoted(file.refine()));
      }
    }
    if (file.has_deadline_seconds()) {
      settings.deadline_seconds = positive(path + ".deadline_seconds", file.deadline_seconds());
    }
    if (file.has_team_search()) {
      try {
        settings.team_search = parseTeamSearch(file.team_search());
      } catch (const InvalidArgument&) {
        fail(path + ".team_search", "must be exact, coordinate_descent or auto",
             quoted(file.team_search()));
      }
      // Only geolocation (the refinable mission) has a team; SPLAM plans one robot.
      if (settings.team_search == TeamSearch::kCoordinateDescent && !refinable) {
        fail(path + ".team_search", "must be exact (SPLAM plans one robot)",
             quoted(file.team_search()));
      }
    }
    if (file.has_threads()) {
      settings.threads = integerInRange(path + ".threads", file.threads(), 1, 256);
    }
    if (file.has_tie_break()) settings.tie_break = file.tie_break();
    if (file.has_long_term_reward()) {
      const std::string at = path + ".long_term_reward";
      // Only the geolocation (the refinable mission's) exact search ranks by it.
      if (!refinable) fail(at, "must be absent (only geolocation plans have a long-term reward)");
      if (settings.team_search == TeamSearch::kCoordinateDescent) {
        fail(at, "needs team_search exact or auto (coordinate descent does not rank by it)",
             quoted(file.team_search()));
      }
      settings.long_term_reward.enabled = true;
      if (file.long_term_reward().has_discount()) {
        settings.long_term_reward.discount =
            inRange(at + ".discount", file.long_term_reward().discount(), 0.0, 1.0);
      }
    }
    // The core's own validator stays the authority on what it accepts.
    if (const std::string problem = settings.validate(); !problem.empty()) {
      throw ScenarioError(source_ + ": " + path + "." + problem);
    }
    return settings;
  }

  template <typename List>
  std::vector<ObjectivePhase> schedule(const std::string& path, const List& phases,
                                       Measure default_measure) const {
    if (phases.empty()) return {{0, default_measure}};
    std::vector<ObjectivePhase> schedule;
    for (int i = 0; i < phases.size(); ++i) {
      const pb::ObjectivePhase& phase = phases[i];
      const std::string at = indexed(path, i);
      if (i == 0 && phase.from_step() != 0) {
        fail(at + ".from_step", "must be 0 (the schedule starts at step 0)",
             std::to_string(phase.from_step()));
      }
      if (i > 0 && phase.from_step() <= schedule.back().from_step) {
        fail(at + ".from_step",
             "must be > " + std::to_string(schedule.back().from_step) +
                 " (phases sorted by from_step)",
             std::to_string(phase.from_step()));
      }
      ObjectivePhase parsed;
      parsed.from_step = phase.from_step();
      try {
        parsed.measure = parseMeasure(phase.measure());
      } catch (const InvalidArgument&) {
        fail(at + ".measure", "must be trace, trace_per_row, min_eig, max_eig or log_det",
             quoted(phase.measure()));
      }
      schedule.push_back(parsed);
    }
    return schedule;
  }

  GeolocationMissionConfig geolocation(const pb::GeolocationMission& file,
                                       const std::string& name) const {
    const std::string path = "geolocation";
    GeolocationMissionConfig config;
    config.name = name;
    if (file.has_step_seconds()) {
      config.step_seconds = within(path + ".step_seconds", file.step_seconds(), kStepSeconds);
    }
    if (file.has_steps())
      config.steps = integerInRange(path + ".steps", file.steps(), 1, kMaxSteps);
    if (file.has_seed()) config.seed = file.seed();
    config.area = area(path + ".area", file.has_area(), file.area());

    if (file.robots().empty()) fail(path + ".robots", "must list at least one UAV", "none");
    std::map<int, int> robot_ids;
    for (int i = 0; i < file.robots_size(); ++i) {
      const RobotId id(uniqueId(path + ".robots", i, file.robots(i), &robot_ids));
      config.uavs.push_back(uav(indexed(path + ".robots", i), file.robots(i), config.area));
      config.uavs.back().id = id;
    }

    if (file.targets().empty()) fail(path + ".targets", "must list at least one target", "none");
    atMostWireTargets(path + ".targets", file.targets_size());
    std::map<int, int> target_ids;
    for (int i = 0; i < file.targets_size(); ++i) {
      const pb::GroundTarget& entry = file.targets(i);
      const std::string at = indexed(path + ".targets", i);
      GeolocationTargetConfig target;
      target.id = TargetId(uniqueId(path + ".targets", i, entry, &target_ids));
      target.position = {within(at + ".x", entry.x(), kCoordinate),
                         within(at + ".y", entry.y(), kCoordinate),
                         within(at + ".z", entry.z(), kCoordinate)};
      if (entry.has_known_at_start()) target.known_at_start = entry.known_at_start();
      if (entry.has_prior_stddev_horizontal()) {
        target.prior_stddev_horizontal =
            within(at + ".prior_stddev_horizontal", entry.prior_stddev_horizontal(), kLengthStddev);
      }
      if (entry.has_prior_stddev_vertical()) {
        target.prior_stddev_vertical =
            within(at + ".prior_stddev_vertical", entry.prior_stddev_vertical(), kLengthStddev);
      }
      const double ratio = target.prior_stddev_horizontal / target.prior_stddev_vertical;
      if (ratio > kMaxPriorStddevRatio || ratio < 1.0 / kMaxPriorStddevRatio) {
        fail(at,
             "prior_stddev_horizontal / prior_stddev_vertical must be in [" +
                 numberText(1.0 / kMaxPriorStddevRatio) + ", " + numberText(kMaxPriorStddevRatio) +
                 "] (the information matrix's smallest eigenvalue keeps its digits)",
             numberText(target.prior_stddev_horizontal) + " / " +
                 numberText(target.prior_stddev_vertical));
      }
      config.targets.push_back(target);
    }

    // The camera looks down: a UAV at or below a target could never see it. Distinct altitudes
    // are the paper's answer to inter-UAV collisions (Section 4.2), which the planner does not
    // model, so they are required.
    double highest_target = -std::numeric_limits<double>::infinity();
    for (const GeolocationTargetConfig& target : config.targets) {
      highest_target = std::max(highest_target, target.position.z());
    }
    for (int i = 0; i < file.robots_size(); ++i) {
      const std::string at = indexed(path + ".robots", i) + ".altitude";
      const double altitude = config.uavs[i].initial_pose.altitude;
      if (!(altitude > highest_target)) {
        fail(at, "must be above every target (highest z " + numberText(highest_target) + ")",
             numberText(altitude));
      }
      for (int j = 0; j < i; ++j) {
        if (config.uavs[j].initial_pose.altitude == altitude) {
          fail(at,
               "must differ from " + indexed(path + ".robots", j) +
                   ".altitude (UAVs are separated by altitude; the planner does not avoid "
                   "collisions)",
               numberText(altitude));
        }
      }
    }

    if (file.has_initialisation()) {
      const pb::TargetInitialisation& entry = file.initialisation();
      const std::string at = path + ".initialisation";
      if (entry.has_ground_height()) {
        config.initialisation.ground_height =
            within(at + ".ground_height", entry.ground_height(), kCoordinate);
      }
      if (entry.has_ground_height_stddev()) {
        config.initialisation.ground_height_stddev =
            within(at + ".ground_height_stddev", entry.ground_height_stddev(), kLengthStddev);
      }
      if (entry.has_regulariser()) {
        config.initialisation.regulariser =
            within(at + ".regulariser", entry.regulariser(), kRegulariser);
      }
    }
    // A target unknown at start is placed where its first ray meets the ground plane: the plane
    // must lie below every UAV, or the ray never reaches it.
    const bool any_unknown =
        std::any_of(config.targets.begin(), config.targets.end(),
                    [](const GeolocationTargetConfig& target) { return !target.known_at_start; });
    if (any_unknown) {
      for (int i = 0; i < file.robots_size(); ++i) {
        const double altitude = config.uavs[i].initial_pose.altitude;
        if (!(config.initialisation.ground_height < altitude)) {
          fail(path + ".initialisation.ground_height",
               "must be below every UAV (a target unknown at start is placed where its first ray "
               "meets it; " +
                   indexed(path + ".robots", i) + ".altitude is " + numberText(altitude) + ")",
               numberText(config.initialisation.ground_height));
        }
      }
    }
    if (file.has_safety_distance()) {
      config.safety_distance = within(path + ".safety_distance", file.safety_distance(), kDistance);
    }
    if (file.has_zone_shift_sigmas()) {
      const std::string field = path + ".zone_shift_sigmas";
      if (!(file.zone_shift_sigmas() >= 0.0 && file.zone_shift_sigmas() <= 10.0)) {
        fail(field, "must be in [0, 10]", numberText(file.zone_shift_sigmas()));
      }
      config.zone_shift_sigmas = file.zone_shift_sigmas();
    }
    if (file.has_arc_samples()) {
      config.arc_samples =
          integerInRange(path + ".arc_samples", file.arc_samples(), 1, kMaxArcSamples);
    }
    config.planner = planner(path + ".planner", file.planner(), /*refinable=*/true);
    config.objective_schedule =
        schedule(path + ".objective_schedule", file.objective_schedule(), Measure::kMinEigenvalue);
    return config;
  }

  GeolocationUavConfig uav(const std::string& path, const pb::Uav& file,
                           const WorkingArea& working_area) const {
    GeolocationUavConfig uav;
    double bank_limit_deg = radiansToDegrees(uav.model.bank_limit);
    if (file.has_bank_limit_deg()) {
      bank_limit_deg = inRange(path + ".bank_limit_deg", file.bank_limit_deg(), 0.0, 90.0);
      uav.model.bank_limit = degreesToRadians(bank_limit_deg);
    }
    if (file.has_speed()) uav.model.speed = within(path + ".speed", file.speed(), kSpeed);
    if (file.has_roll_rate_limit_deg_per_step()) {
      uav.model.roll_rate_limit = degreesToRadians(
          positive(path + ".roll_rate_limit_deg_per_step", file.roll_rate_limit_deg_per_step()));
    }

    if (!file.has_initial_pose()) fail(path + ".initial_pose", "must be set");
    const pb::UavInitialPose& pose = file.initial_pose();
    insideArea(path + ".initial_pose", working_area, pose.x(), pose.y());
    if (!(std::abs(pose.roll_deg()) <= bank_limit_deg)) {
      fail(path + ".initial_pose.roll_deg",
           "must be in [" + numberText(-bank_limit_deg) + ", " + numberText(bank_limit_deg) +
               "] (the bank limit)",
           numberText(pose.roll_deg()));
    }
    uav.initial_pose.x = pose.x();
    uav.initial_pose.y = pose.y();
    uav.initial_pose.heading = wrapAngle(
        degreesToRadians(within(path + ".initial_pose.heading_deg", pose.heading_deg(), kHeading)));
    uav.initial_pose.roll = degreesToRadians(pose.roll_deg());
    if (!file.has_altitude()) fail(path + ".altitude", "must be set");
    uav.initial_pose.altitude = within(path + ".altitude", file.altitude(), kCoordinate);

    if (file.has_camera()) {
      const pb::Camera& camera = file.camera();
      const std::string at = path + ".camera";
      if (camera.has_half_field_of_view_deg()) {
        uav.camera.half_field_of_view = degreesToRadians(
            inRange(at + ".half_field_of_view_deg", camera.half_field_of_view_deg(), 0.0, 90.0));
      }
      if (camera.has_bearing_stddev_deg()) {
        uav.camera.bearing_stddev = degreesToRadians(
            within(at + ".bearing_stddev_deg", camera.bearing_stddev_deg(), kAngleStddev));
      }
      if (camera.has_elevation_stddev_deg()) {
        uav.camera.elevation_stddev = degreesToRadians(
            within(at + ".elevation_stddev_deg", camera.elevation_stddev_deg(), kAngleStddev));
      }
    }
    uav.roll_options = optionsInRadians(path + ".roll_options_deg", file.roll_options_deg(),
                                        bank_limit_deg, "the bank limit");
    if (file.has_fixed_roll_deg()) {
      if (!(std::abs(file.fixed_roll_deg()) <= bank_limit_deg)) {
        fail(path + ".fixed_roll_deg",
             "must be in [" + numberText(-bank_limit_deg) + ", " + numberText(bank_limit_deg) +
                 "] (the bank limit)",
             numberText(file.fixed_roll_deg()));
      }
      uav.fixed_roll = degreesToRadians(file.fixed_roll_deg());
    }
    return uav;
  }

  SplamMissionConfig splam(const pb::SplamMission& file, const std::string& name) const {
    const std::string path = "splam";
    SplamMissionConfig config;
    config.name = name;
    if (file.has_step_seconds()) {
      config.step_seconds = within(path + ".step_seconds", file.step_seconds(), kStepSeconds);
    }
    if (file.has_steps())
      config.steps = integerInRange(path + ".steps", file.steps(), 1, kMaxSteps);
    if (file.has_seed()) config.seed = file.seed();
    config.area = area(path + ".area", file.has_area(), file.area());

    if (!file.has_robot()) fail(path + ".robot", "must be set");
    const pb::SplamRobot& robot = file.robot();
    const std::string at = path + ".robot";
    if (robot.has_id()) {
      if (robot.id() < 0) fail(at + ".id", "must be >= 0", std::to_string(robot.id()));
      config.robot = RobotId(robot.id());
    } else {
      config.robot = RobotId(0);
    }
    if (!robot.has_initial_pose()) fail(at + ".initial_pose", "must be set");
    const pb::PlanarPose& pose = robot.initial_pose();
    insideArea(at + ".initial_pose", config.area, pose.x(), pose.y());
    config.initial_pose = {pose.x(), pose.y(),
                           wrapAngle(degreesToRadians(within(at + ".initial_pose.heading_deg",
                                                             pose.heading_deg(), kHeading)))};
    if (robot.has_initial_pose_stddev()) {
      const pb::PlanarPoseStddev& stddev = robot.initial_pose_stddev();
      const std::string s = at + ".initial_pose_stddev";
      const Eigen::Vector3d sigma(
          within(s + ".x", stddev.x(), kDistance), within(s + ".y", stddev.y(), kDistance),
          degreesToRadians(within(s + ".heading_deg", stddev.heading_deg(), kHeadingStddev)));
      config.initial_covariance = sigma.cwiseProduct(sigma).asDiagonal();
    }
    if (robot.has_velocity()) config.velocity = within(at + ".velocity", robot.velocity(), kSpeed);
    // Turn rates [deg/s]: at most half a turn in one step.
    const double max_turn_rate = kMaxTurnPerStepDeg / config.step_seconds;
    const std::string turn_limit =
        "half a turn in a step of " + numberText(config.step_seconds) + " s";
    config.turn_rate_options =
        optionsInRadians(at + ".turn_rate_options_deg_per_s", robot.turn_rate_options_deg_per_s(),
                         max_turn_rate, turn_limit);
    if (robot.has_fixed_turn_rate_deg_per_s()) {
      const double rate = robot.fixed_turn_rate_deg_per_s();
      if (!(std::abs(rate) <= max_turn_rate)) {
        fail(at + ".fixed_turn_rate_deg_per_s",
             "must be in [" + numberText(-max_turn_rate) + ", " + numberText(max_turn_rate) +
                 "] (" + turn_limit + ")",
             numberText(rate));
      }
      config.fixed_turn_rate = degreesToRadians(rate);
    }
    if (robot.has_control_noise()) {
      const pb::ControlNoise& noise = robot.control_noise();
      const std::string n = at + ".control_noise";
      const double velocity_variance =
          within(n + ".velocity_variance", noise.velocity_variance(),
                 {0.0, kSpeed.high * kSpeed.high, false, "the square of the fastest speed"});
      const double turn_rate_stddev = degreesToRadians(
          within(n + ".turn_rate_stddev_deg_per_s", noise.turn_rate_stddev_deg_per_s(),
                 {0.0, max_turn_rate, false, turn_limit.c_str()}));
      config.control_noise =
          Eigen::Vector2d(velocity_variance, turn_rate_stddev * turn_rate_stddev).asDiagonal();
    }

    if (file.has_sensor()) {
      const pb::RangeBearingSensor& sensor = file.sensor();
      const std::string s = path + ".sensor";
      if (sensor.unlimited()) {
        if (sensor.has_max_range()) {
          fail(s + ".max_range", "must not be set when unlimited is true",
               numberText(sensor.max_range()));
        }
        if (sensor.has_half_field_of_view_deg()) {
          fail(s + ".half_field_of_view_deg", "must not be set when unlimited is true",
               numberText(sensor.half_field_of_view_deg()));
        }
        config.sensor.max_range = std::numeric_limits<double>::infinity();
        config.sensor.half_field_of_view = kPi;
      }
      if (sensor.has_max_range()) {
        config.sensor.max_range = within(s + ".max_range", sensor.max_range(), kPositiveDistance);
      }
      if (sensor.has_half_field_of_view_deg()) {
        config.sensor.half_field_of_view = degreesToRadians(inRange(
            s + ".half_field_of_view_deg", sensor.half_field_of_view_deg(), 0.0, 180.0, true));
      }
      if (sensor.has_range_stddev()) {
        config.sensor.range_stddev =
            within(s + ".range_stddev", sensor.range_stddev(), kLengthStddev);
      }
      if (sensor.has_bearing_stddev_deg()) {
        config.sensor.bearing_stddev = degreesToRadians(
            within(s + ".bearing_stddev_deg", sensor.bearing_stddev_deg(), kAngleStddev));
      }
    }

    if (file.features().empty()) fail(path + ".features", "must list at least one feature", "none");
    atMostWireTargets(path + ".features", file.features_size());
    std::map<int, int> feature_ids;
    for (int i = 0; i < file.features_size(); ++i) {
      const pb::Feature& entry = file.features(i);
      SimulatedFeature feature;
      feature.id = TargetId(uniqueId(path + ".features", i, entry, &feature_ids));
      insideArea(indexed(path + ".features", i), config.area, entry.x(), entry.y());
      feature.position = {entry.x(), entry.y()};
      config.features.push_back(feature);
    }
    if (file.has_safety_distance()) {
      config.safety_distance = within(path + ".safety_distance", file.safety_distance(), kDistance);
    }
    if (file.has_simulated_noise_scale()) {
      config.simulated_noise_scale =
          within(path + ".simulated_noise_scale", file.simulated_noise_scale(), kNoiseScale);
    }
    config.planner = planner(path + ".planner", file.planner(), /*refinable=*/false);
    config.objective_schedule =
        schedule(path + ".objective_schedule", file.objective_schedule(), Measure::kTracePerRow);
    return config;
  }

  std::string source_;
};

}  // namespace

Scenario parseScenario(const std::string& text, const std::string& source) {
  google::protobuf::TextFormat::Parser parser;
  FirstSyntaxError errors;
  parser.RecordErrorsTo(&errors);
  parser.AllowUnknownField(false);
  pb::Scenario file;
  const bool parsed = parser.ParseFromString(text, &file);
  if (const std::optional<std::string> error = errors.format(source)) throw ScenarioError(*error);
  if (!parsed) throw ScenarioError(source + ": cannot parse the scenario text");
  return ScenarioReader(source).read(file);
}

Scenario loadScenario(const std::string& path) {
  std::string text;
  try {
    text = readInputFile(path, kMaxScenarioBytes, "a scenario");
  } catch (const InputFileError& error) {
    throw ScenarioError(error.what());
  }
  return parseScenario(text, path);
}

const std::string& scenarioName(const Scenario& scenario) {
  return std::visit([](const auto& mission) -> const std::string& { return mission.name; },
                    scenario.mission);
}

std::string missionKind(const Scenario& scenario) {
  return std::holds_alternative<GeolocationMissionConfig>(scenario.mission) ? "geolocation"
                                                                            : "splam";
}

const PlannerSettings& plannerSettings(const Scenario& scenario) {
  return std::visit([](const auto& mission) -> const PlannerSettings& { return mission.planner; },
                    scenario.mission);
}

}  // namespace igmpc
