#pragma once
/// \file
/// Agents that are quadrotors (issue item 6; the seed simulates its "holonomic quad rotorcraft"
/// as double integrators): each agent is the chapter-2 12-state model under a cascade
/// controller whose position loop tracks the flocking acceleration. Every control step the
/// reference is the double integrator's own next state, q + p·Δt + ½u·Δt², p + u·Δt, with u as
/// the acceleration feed-forward; the flock then sees the quadrotor's actual position and
/// velocity. The tilt limit and rotor saturation bound what a quadrotor can follow.

#include "control/controller.h"
#include "control/flock_simulation.h"
#include "control/quadrotor_model.h"
#include "control/simulator.h"

namespace limbic {

/// An AgentPlant of `initial.q.size()` quadrotors hovering at the initial positions (2-D flocks
/// fly in the plane z = 0 and see only x, y). Each agent's controller is a copy of `controller`.
/// An agent whose flight diverges gets non-finite states, which the simulation reports.
/// The gains of the quadrotor agents' PID cascade (control/config/flock_agent_pid_gains.yaml,
/// whose header says why they are not the shipped pid_gains.yaml).
ControllerGains flockAgentGains();

AgentPlant makeQuadrotorAgents(const FlockSnapshot& initial, int dimension, const QuadrotorParams& params,
                               const Controller& controller, const SimulationConfig& config);

}  // namespace limbic
