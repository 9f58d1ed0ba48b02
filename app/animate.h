#pragma once
// --headless --animate FILE: the run as it unfolds, as an animated GIF or an MP4 video
// (ui/animation.h), with --out DIR also the usual outputs of the run.

#include <atomic>

#include "app/cli.h"

namespace fpi::app {

// Runs the scenario (progress in cycles on stderr), then draws the frames (progress in
// frames). Ctrl+C (SIGINT) or SIGTERM while the run computes: the run's outputs as a
// stopped run, and no animation; while the frames are drawn: the frames so far as a
// shorter, valid animation. Returns 0, or 1 when stopped or a file could not be written.
int runAnimate(const Options& o, const std::atomic<bool>* stop);

}  // namespace fpi::app
