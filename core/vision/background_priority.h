#pragma once
/// The camera's capture (or rendering) and the vision pipeline are the heavy, bursty work of a DeltaPick
/// process; the control loop, the cell's timers (the valve) and, on the virtual rig, the simulated
/// drives and plant are light but must run on time. On a small PC these share two cores, and a control
/// cycle held off for ~70 ms during a fast move is a following error (the drives keep the last speed
/// command). The heavy threads therefore run at a lower priority: on Linux nice +10 for the calling
/// thread only (a CFS weight of 110 against 1024), which needs no privileges and still gives them every
/// cycle the time-critical threads leave idle.

namespace deltapick::vision {

/// The nice increment of background work.
inline constexpr int kBackgroundNice = 10;

/// Lowers the calling thread's priority by `increment` nice levels (capped at 19). Returns false where
/// the platform has no per-thread priority or the call failed (the thread then runs as it was).
bool lowerCurrentThreadPriority(int increment = kBackgroundNice);

/// The calling thread's nice value; 0 where it cannot be read.
[[nodiscard]] int currentThreadNice();

} // namespace deltapick::vision
