// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/signal/checks.hpp"

#include <cmath>

#include <fmt/format.h>

#include "railnoise/core/error.hpp"

namespace railnoise::signal {

void require_signal(std::span<const double> x, std::string_view what) {
  if (x.empty()) throw_input_error(what, "", "the signal is empty; at least one sample is needed");
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]))
      throw_input_error(what, fmt::format("{}", x[i]),
                        fmt::format("sample {} is not a finite number (NaN or infinite); every "
                                    "sample must be finite",
                                    i));
  }
}

void require_sampling_rate(double fs) {
  if (!(std::isfinite(fs) && fs > 0))
    throw_input_error("sampling rate", fmt::format("{}", fs),
                      "the sampling rate must be a finite number > 0 Hz");
}

void require_below_nyquist(double f, double fs, std::string_view what) {
  if (!(std::isfinite(f) && f > 0 && f < 0.5 * fs))
    throw_input_error(what, fmt::format("{} Hz", f),
                      fmt::format("must lie strictly between 0 Hz and the Nyquist frequency "
                                  "fs/2 = {} Hz",
                                  0.5 * fs));
}

void require_positive(double value, std::string_view what) {
  if (!(std::isfinite(value) && value > 0))
    throw_input_error(what, fmt::format("{}", value), "must be a finite number > 0");
}

}  // namespace railnoise::signal
