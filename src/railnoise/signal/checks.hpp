// SPDX-License-Identifier: GPL-3.0-or-later
// Input checks shared by the signal library. Every failure is a railnoise::InputError whose
// Diagnostic names the offending quantity (key) and states the rule in a sentence.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "railnoise/core/error.hpp"

namespace railnoise::signal {

// Throws InputError{key = what, rule = message}.
using railnoise::throw_input_error;  // core/error.hpp

// A time history must be non-empty and contain only finite samples.
void require_signal(std::span<const double> x, std::string_view what = "signal");
// Sampling rate must be finite and > 0 (Hz).
void require_sampling_rate(double fs);
// A frequency must be finite and strictly inside (0, fs/2) (Hz).
void require_below_nyquist(double f, double fs, std::string_view what);
// A strictly positive, finite value.
void require_positive(double value, std::string_view what);

}  // namespace railnoise::signal
