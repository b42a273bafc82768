// Free motions with OMPL (Sucan, Moll, Kavraki, "The Open Motion Planning Library", IEEE
// RAM 2012). The sampler is seeded per query and the simplification is deterministic, so a
// path does not depend on which queries ran before it in the process, nor on threads.
#include "free_motion.h"

#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <mutex>
#include <sstream>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/geometric/planners/rlrt/BiRLRT.h>
#include <ompl/geometric/planners/rlrt/RLRT.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyLBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/geometric/planners/stride/STRIDE.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

namespace pilepick::planning_detail {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

using Factory = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&)>;

template <class P>
Factory make() {
  return [](const ob::SpaceInformationPtr& si) { return std::make_shared<P>(si); };
}

// The geometric planners OMPL ships that need nothing but the space (the experience-based,
// task-space, vector-field and decomposition planners need more and are left out).
const std::map<std::string, Factory>& factories() {
  static const std::map<std::string, Factory> all{
      {"ABITstar", make<og::ABITstar>()},   {"AITstar", make<og::AITstar>()},
      {"BFMT", make<og::BFMT>()},           {"BiEST", make<og::BiEST>()},
      {"BiRLRT", make<og::BiRLRT>()},       {"BiTRRT", make<og::BiTRRT>()},
      {"BITstar", make<og::BITstar>()},     {"BKPIECE1", make<og::BKPIECE1>()},
      {"EST", make<og::EST>()},             {"FMT", make<og::FMT>()},
      {"InformedRRTstar", make<og::InformedRRTstar>()},
      {"KPIECE1", make<og::KPIECE1>()},     {"LazyLBTRRT", make<og::LazyLBTRRT>()},
      {"LazyPRM", make<og::LazyPRM>()},     {"LazyPRMstar", make<og::LazyPRMstar>()},
      {"LazyRRT", make<og::LazyRRT>()},     {"LBKPIECE1", make<og::LBKPIECE1>()},
      {"LBTRRT", make<og::LBTRRT>()},       {"PDST", make<og::PDST>()},
      {"PRM", make<og::PRM>()},             {"PRMstar", make<og::PRMstar>()},
      {"ProjEST", make<og::ProjEST>()},     {"RLRT", make<og::RLRT>()},
      {"RRT", make<og::RRT>()},             {"RRTConnect", make<og::RRTConnect>()},
      {"RRTsharp", make<og::RRTsharp>()},   {"RRTstar", make<og::RRTstar>()},
      {"RRTXstatic", make<og::RRTXstatic>()}, {"SBL", make<og::SBL>()},
      {"SORRTstar", make<og::SORRTstar>()}, {"SPARS", make<og::SPARS>()},
      {"SPARStwo", make<og::SPARStwo>()},   {"SST", make<og::SST>()},
      {"STRIDE", make<og::STRIDE>()},       {"TRRT", make<og::TRRT>()},
  };
  return all;
}

// Uniform sampling from a generator of its own, seeded by the query: OMPL's default
// samplers draw their seeds from one process-wide sequence.
class SeededSampler : public ob::StateSampler {
public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed) : ob::StateSampler(space) { rng_.setLocalSeed(seed); }

  void sampleUniform(ob::State* state) override {
    if (auto* se3 = dynamic_cast<const ob::SE3StateSpace*>(space_)) {
      const ob::RealVectorBounds& b = se3->getBounds();
      auto* s = state->as<ob::SE3StateSpace::StateType>();
      s->setXYZ(rng_.uniformReal(b.low[0], b.high[0]), rng_.uniformReal(b.low[1], b.high[1]),
                rng_.uniformReal(b.low[2], b.high[2]));
      double q[4];
      rng_.quaternion(q);
      s->rotation().x = q[0], s->rotation().y = q[1], s->rotation().z = q[2], s->rotation().w = q[3];
      return;
    }
    const auto* rv = space_->as<ob::RealVectorStateSpace>();
    const ob::RealVectorBounds& b = rv->getBounds();
    auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    for (unsigned i = 0; i < rv->getDimension(); ++i) s->values[i] = rng_.uniformReal(b.low[i], b.high[i]);
  }

  // Near `near`: a uniform sample, moved towards it until it lies within `distance`.
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    sampleUniform(state);
    const double d = space_->distance(near, state);
    if (d > distance) space_->interpolate(near, state, rng_.uniform01() * distance / d, state);
  }

  void sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) override {
    sampleUniformNear(state, mean, std::abs(rng_.gaussian(0, std_dev)));
  }
};

Configuration toConfiguration(const Robot& robot, const ob::StateSpace& space, const ob::State* s) {
  std::vector<double> reals;
  space.copyToReals(reals, s);
  if (robot.space() == Robot::Space::Joints) return reals;
  return {reals[0], reals[1], reals[2], reals[6], reals[3], reals[4], reals[5]};  // OMPL: x y z, qx qy qz qw
}

void fromConfiguration(const Robot& robot, const ob::StateSpace& space, const Configuration& q, ob::State* s) {
  if (robot.space() == Robot::Space::Joints) return space.copyFromReals(s, q);
  space.copyFromReals(s, {q[0], q[1], q[2], q[4], q[5], q[6], q[3]});
}

ob::StateSpacePtr spaceOf(const Robot& robot) {
  const std::vector<double> lo = robot.lowerBounds(), hi = robot.upperBounds();
  ob::RealVectorBounds bounds(static_cast<unsigned>(lo.size()));
  for (std::size_t i = 0; i < lo.size(); ++i) bounds.setLow(i, lo[i]), bounds.setHigh(i, hi[i]);
  if (robot.space() == Robot::Space::Joints) {
    auto rv = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(lo.size()));
    rv->setBounds(bounds);
    rv->setup();  // copyToReals / copyFromReals need the value locations setup() computes
    return rv;
  }
  auto se3 = std::make_shared<ob::SE3StateSpace>();
  se3->setBounds(bounds);
  // OMPL's SO(3) distance is half the turn angle: weighted by twice the reach, a distance
  // is about how far the robot's farthest point moves, so one resolution serves both.
  se3->setSubspaceWeight(1, 2 * robot.reach());
  se3->setup();
  return se3;
}

// Deterministic shortcutting: from each kept state, jump to the farthest later one the
// straight motion reaches.
std::vector<ob::State*> shortcut(const ob::SpaceInformation& si, const std::vector<ob::State*>& states) {
  std::vector<ob::State*> kept{states.front()};
  std::size_t i = 0;
  while (i + 1 < states.size()) {
    std::size_t j = states.size() - 1;
    while (j > i + 1 && !si.checkMotion(states[i], states[j])) --j;
    kept.push_back(states[j]);
    i = j;
  }
  return kept;
}

std::string seconds(double s) {
  std::ostringstream out;
  out << s << " s";
  return out.str();
}

}  // namespace

bool knownPlanner(const std::string& name) { return factories().count(name) > 0; }

std::vector<std::string> plannerNames() {
  std::vector<std::string> out;
  for (const auto& [name, f] : factories()) out.push_back(name);
  return out;
}

namespace {

void quietOnce(std::uint32_t seed) {
  static std::once_flag quiet;
  std::call_once(quiet, [&] {
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl::RNG::setSeed(seed);  // for what still draws from OMPL's own sequence
  });
}

// One free-motion problem as OMPL poses it: the robot's space with a seeded sampler,
// the validity function, the resolution, start and goal.
std::unique_ptr<og::SimpleSetup> problemOf(const Robot& robot, const Validity& valid, const Configuration& from,
                                           const Configuration& to, const PlannerSettings& settings,
                                           std::uint32_t seed) {
  ob::StateSpacePtr space = spaceOf(robot);
  space->setStateSamplerAllocator(
      [seed](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, seed); });
  auto setup = std::make_unique<og::SimpleSetup>(space);
  const ob::StateSpace* sp = space.get();
  setup->setStateValidityChecker(
      [&robot, valid, sp](const ob::State* s) { return valid(toConfiguration(robot, *sp, s)); });
  setup->getSpaceInformation()->setStateValidityCheckingResolution(settings.check_resolution / space->getMaximumExtent());
  ob::ScopedState<> start(space), goal(space);
  fromConfiguration(robot, *sp, from, start.get());
  fromConfiguration(robot, *sp, to, goal.get());
  setup->setStartAndGoalStates(start, goal);
  return setup;
}

}  // namespace

FreeMotion planFreeMotion(const Robot& robot, const Validity& valid, const Configuration& from,
                          const Configuration& to, const PlannerSettings& settings, std::uint32_t seed) {
  quietOnce(settings.seed);
  const auto factory = factories().find(settings.planner);
  if (factory == factories().end()) throw std::invalid_argument("planning: unknown planner " + settings.planner);

  const auto t0 = std::chrono::steady_clock::now();
  const std::unique_ptr<og::SimpleSetup> problem = problemOf(robot, valid, from, to, settings, seed);
  og::SimpleSetup& setup = *problem;
  const ob::SpaceInformationPtr& si = setup.getSpaceInformation();
  const ob::ScopedState<> start(si->getStateSpace(), setup.getProblemDefinition()->getStartState(0));
  const ob::ScopedState<> goal(si->getStateSpace(),
                               setup.getProblemDefinition()->getGoal()->as<ob::GoalState>()->getState());
  const ob::StateSpace& sp = *si->getStateSpace();

  FreeMotion out;
  const auto done = [&] {
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  };
  si->setup();
  if (settings.straight_first && si->checkMotion(start.get(), goal.get())) {
    out.found = out.straight = true;
    out.states = {from, to};
    return done();
  }
  ob::PlannerPtr planner = factory->second(si);
  // A linear neighbour search has no random pivots: the tree grows the same way each run.
  if (auto* rrtc = dynamic_cast<og::RRTConnect*>(planner.get()))
    rrtc->setNearestNeighbors<ompl::NearestNeighborsLinear>();
  setup.setPlanner(planner);
  const ob::PlannerStatus status = setup.solve(settings.time_limit);
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    out.reason = status == ob::PlannerStatus::TIMEOUT || status == ob::PlannerStatus::APPROXIMATE_SOLUTION
                     ? "the time limit was reached (" + seconds(settings.time_limit) + ") without a path"
                     : std::string("the planner found no path (") + status.asString() + ")";
    return done();
  }
  std::vector<ob::State*> states = setup.getSolutionPath().getStates();
  if (settings.simplify && states.size() > 2) states = shortcut(*si, states);
  for (const ob::State* s : states) out.states.push_back(toConfiguration(robot, sp, s));
  out.states.front() = from;  // exactly the given ends, not their round trip through OMPL
  out.states.back() = to;
  out.found = true;
  return done();
}

}  // namespace pilepick::planning_detail

namespace pilepick::planning_detail {

void benchmarkFreeMotion(const Robot& robot, const Validity& valid, const Configuration& from, const Configuration& to,
                         const PlannerSettings& settings, const std::vector<std::string>& planners, int runs,
                         const std::string& name, const std::string& log_file) {
  quietOnce(settings.seed);
  const std::unique_ptr<og::SimpleSetup> problem = problemOf(robot, valid, from, to, settings, settings.seed);
  ompl::tools::Benchmark benchmark(*problem, name);
  for (const std::string& p : planners) {
    const auto factory = factories().find(p);
    if (factory == factories().end()) throw std::invalid_argument("planning: unknown planner " + p);
    benchmark.addPlanner(factory->second(problem->getSpaceInformation()));
  }
  ompl::tools::Benchmark::Request request(settings.time_limit, 4096.0, static_cast<unsigned>(runs));
  request.displayProgress = false;
  request.saveConsoleOutput = false;
  request.simplify = settings.simplify;
  benchmark.benchmark(request);
  if (!benchmark.saveResultsToFile(log_file.c_str()))
    throw std::runtime_error("planning: could not write OMPL's benchmark log " + log_file);
}

}  // namespace pilepick::planning_detail
