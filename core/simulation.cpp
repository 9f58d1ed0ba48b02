#include "core/simulation.h"

#include <cmath>
#include <memory>
#include <utility>

#include "core/deformation_kinds.h"
#include "core/engine.h"
#include "core/plant_kinds.h"

namespace fpi {

std::int64_t firstCycleAtOrAfter(double t, double cycleTime_s, std::int64_t never) {
  if (!(t > 0.0)) return 0;
  const double guess = std::ceil(t / cycleTime_s);
  if (!(guess < static_cast<double>(never))) return never;
  auto i = static_cast<std::int64_t>(guess);
  // i·δt as the loop computes t_i; the quotient's rounding may be one off either way.
  while (i > 0 && static_cast<double>(i - 1) * cycleTime_s >= t) --i;
  while (i < never && static_cast<double>(i) * cycleTime_s < t) ++i;
  return i;
}

namespace detail {

std::unique_ptr<Engine> makeEngine(const Scenario& s) {
  return withKind(s.plant.kind, PlantKinds{}, [&]<class Plant>() {
    return withKind(s.model.kind, PlantKinds{}, [&]<class Model>() {
      return withDeformation(s.controller.deformation, DeformationKinds{},
                             [&]<template <class> class Deformation>() -> std::unique_ptr<Engine> {
                               return std::make_unique<EngineFor<Plant, Model, Deformation>>(s);
                             });
    });
  });
}

}  // namespace detail

Simulation::Simulation(const Scenario& s) : engine_(detail::makeEngine(s)) {}
Simulation::Simulation(std::unique_ptr<detail::Engine> engine) : engine_(std::move(engine)) {}
Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

bool Simulation::step(Sample& row) { return engine_->step(row); }
std::size_t Simulation::run(std::span<Sample> rows) { return engine_->run(rows.data(), rows.size()); }
double Simulation::addEvent(std::vector<Assignment> set) { return engine_->addEvent(std::move(set)); }
double Simulation::addDisturbance(Disturbance d) { return engine_->addDisturbance(d); }
const Scenario& Simulation::scenario() const { return engine_->scenario(); }
std::int64_t Simulation::totalCycles() const { return engine_->totalCycles(); }
std::int64_t Simulation::cyclesDone() const { return engine_->outcome().steps; }
const RunOutcome& Simulation::outcome() const { return engine_->outcome(); }
BufferSnapshot Simulation::buffers() const { return engine_->buffers(); }

}  // namespace fpi
