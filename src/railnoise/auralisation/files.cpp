// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/auralisation/files.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "railnoise/analysis/wav.hpp"
#include "railnoise/core/error.hpp"
#include "railnoise/signal/levels.hpp"

namespace railnoise::auralisation {

namespace {

double peak_of(const std::vector<double>& p) {
  double m = 0;
  for (double v : p) m = std::max(m, std::abs(v));
  return m;
}

std::string comment_for(const Recording& r, double full_scale) {
  return fmt::format("railnoise auralisation ({}) at receiver {}: sound pressure, 0 dBFS = {:g} Pa (railnoise analyze "
                     "FILE --weighting A --calibration {:g}); calibrated to L_Aeq = {:.2f} dB ({})",
                     r.kind, r.receiver, full_scale, full_scale, r.target_LAeq_dB, r.target_source);
}

}  // namespace

nlohmann::json recordings_json(const std::vector<Recording>& recordings, const std::vector<WrittenFile>& files) {
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t i = 0; i < recordings.size(); ++i) {
    const auto& r = recordings[i];
    const auto& f = files[i];
    std::vector<std::string> labels;
    for (const auto& b : r.bands.bands) labels.push_back(b.label);
    list.push_back({{"file", f.file},
                    {"receiver", r.receiver},
                    {"kind", r.kind},
                    {"duration_s", f.duration_s},
                    {"full_scale_Pa", f.full_scale_Pa},
                    {"analyze", fmt::format("railnoise analyze {} --weighting A --calibration {:g}", f.file,
                                            f.full_scale_Pa)},
                    {"target_LAeq_dB", r.target_LAeq_dB},
                    {"target_source", r.target_source},
                    {"LAeq_dB", f.LAeq_dB},
                    {"peak_Pa", f.peak_Pa},
                    {"peak_dBFS", 20 * std::log10(f.peak_Pa / f.full_scale_Pa)},
                    {"equalised_bands_Hz", labels},
                    {"equaliser_error_dB", r.equaliser_error_dB},
                    {"notes", r.notes}});
  }
  return {{"sampling_rate_Hz", kWavRate_Hz},
          {"bits_per_sample", kWavBits},
          {"format", "RIFF/WAVE, PCM, mono, one file per receiver"},
          {"method", "docs/auralisation.md and docs/models.md section 12: the model's band transfer applied to the "
                     "run's velocity histories, moving sources with Doppler shift and 1/r spreading for a train "
                     "pass-by, equalised to the receiver's band spectrum and scaled to the reported L_Aeq"},
          {"files", list}};
}

std::vector<std::string> write_recordings(const std::string& dir, const std::vector<Recording>& recordings) {
  std::vector<std::string> names;
  std::vector<WrittenFile> files;
  for (const auto& r : recordings) {
    WrittenFile f;
    f.file = wav_name(r.receiver, recordings.size());
    f.peak_Pa = peak_of(r.p_Pa);
    f.full_scale_Pa = full_scale_for(f.peak_Pa);
    f.LAeq_dB = signal::laeq_db(r.p_Pa, kWavRate_Hz);
    f.duration_s = static_cast<double>(r.p_Pa.size()) / kWavRate_Hz;
    std::vector<double> x = r.p_Pa;
    for (double& v : x) v /= f.full_scale_Pa;
    analysis::write_wav(dir + "/" + f.file, kWavRate_Hz, {x}, kWavBits, false, comment_for(r, f.full_scale_Pa));
    names.push_back(f.file);
    files.push_back(f);
  }
  const std::string path = dir + "/passby_wav.json";
  std::ofstream out(path);
  out << recordings_json(recordings, files).dump(2) << "\n";
  if (!out) throw IoError(fmt::format("cannot write {}", path));
  names.push_back("passby_wav.json");
  return names;
}

}  // namespace railnoise::auralisation
