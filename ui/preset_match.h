#pragma once
// Which preset a scenario is: the window names it in the panel's preset box and its title.

#include <functional>

#include <QString>

#include "core/scenario.h"

namespace fpi::ui {

// The name of the preset equal to `current`, empty when there is none. With several
// controllers (`oneController` false) also a preset that differs only in the controller it
// names: `withMode` gives a preset the window's controller. `selected` (the preset chosen
// in the panel) wins a tie.
QString matchingPreset(const Scenario& current, const QString& selected, bool oneController,
                       const std::function<Scenario(Scenario)>& withMode);

}  // namespace fpi::ui
