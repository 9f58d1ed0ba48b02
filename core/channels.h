#pragma once
// The fifteen recorded channels of one control cycle (docs/method.md §7), declared once.
// Every consumer (CSV writer, plots, legends, tooltips) reads this list.

#include <array>
#include <cstddef>
#include <string_view>

namespace fpi {

// X(identifier, CSV column, unit, plot label, description)
#define FPI_CHANNELS(X)                                                                           \
  X(t, "t", "s", "t", "time of the control cycle, t_i = i·δt")                                    \
  X(qN, "qN", "m", "qᴺ", "nominal position qᴺ(t_i)")                                              \
  X(qN_dot, "qN_dot", "m/s", "q̇ᴺ", "nominal velocity q̇ᴺ(t_i)")                                    \
  X(qN_ddot, "qN_ddot", "m/s²", "q̈ᴺ", "nominal acceleration q̈ᴺ(t_i)")                            \
  X(q, "q", "m", "q", "exact plant position q_i")                                                 \
  X(q_dot, "q_dot", "m/s", "q̇", "exact plant velocity q̇_i")                                       \
  X(q_meas, "q_meas", "m", "q̃", "measured (noisy) position q̃_i")                                  \
  X(q_filt, "q_filt", "m", "q̄", "filtered position q̄_i = F_i[L]")                                 \
  X(q_filt_dot, "q_filt_dot", "m/s", "q̄̇", "filtered velocity (F_i[L] − F_i[L−1])/δt")             \
  X(qdd_des, "qdd_des", "m/s²", "q̈ᴰᵉˢ", "desired acceleration of the kinematic block")            \
  X(qdd_def, "qdd_def", "m/s²", "q̈ᴰᵉᶠ", "deformed acceleration fed to the approximate model")      \
  X(qdd_obs, "qdd_obs", "m/s²", "q̈ᴼᵇˢ", "observed (filtered) acceleration of the controller")     \
  X(qdd, "qdd", "m/s²", "q̈", "realised acceleration (q̇_{i+1} − q̇_i)/δt")                          \
  X(u, "u", "N", "u", "control force u_i from the approximate model")                             \
  X(phi, "phi", "rad", "φ", "angle of the abstract rotation φ_i (0 when none was made)")

enum class Channel : std::size_t {
#define FPI_CHANNEL_ENUM(id, csv, unit, label, description) id,
  FPI_CHANNELS(FPI_CHANNEL_ENUM)
#undef FPI_CHANNEL_ENUM
};

struct ChannelInfo {
  std::string_view csvName;
  std::string_view unit;
  std::string_view label;
  std::string_view description;
};

inline constexpr std::array kChannels = {
#define FPI_CHANNEL_INFO(id, csv, unit, label, description) ChannelInfo{csv, unit, label, description},
    FPI_CHANNELS(FPI_CHANNEL_INFO)
#undef FPI_CHANNEL_INFO
};
inline constexpr std::size_t kChannelCount = kChannels.size();

// One row of the trajectory: the values of cycle i, in channel order, with a named
// accessor per channel (row.q(), row.u()).
struct Sample {
  std::array<double, kChannelCount> values{};

#define FPI_CHANNEL_ACCESSOR(id, csv, unit, label, description)                      \
  double id() const { return values[static_cast<std::size_t>(Channel::id)]; }       \
  double& id() { return values[static_cast<std::size_t>(Channel::id)]; }
  FPI_CHANNELS(FPI_CHANNEL_ACCESSOR)
#undef FPI_CHANNEL_ACCESSOR

  double operator[](Channel c) const { return values[static_cast<std::size_t>(c)]; }
  double& operator[](Channel c) { return values[static_cast<std::size_t>(c)]; }
  const double* data() const { return values.data(); }
  double* data() { return values.data(); }
};
static_assert(sizeof(Sample) == kChannelCount * sizeof(double), "Sample must be a plain row of doubles");

const ChannelInfo& info(Channel c);

// The CSV header line of docs/method.md §7 (no newline).
std::string_view csvHeader();

}  // namespace fpi
