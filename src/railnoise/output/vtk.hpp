// SPDX-License-Identifier: GPL-3.0-or-later
// VTK files of a run's vibration for ParaView (docs/vtk.md), VTK XML with its arrays zlib-compressed
// and base64-encoded inline (format="binary", vtkZLibDataCompressor):
//   vibration.vtu: the mesh (vtk_mesh.hpp) with the band RMS velocity of every point
//     (v_rms_m_per_s_<band>Hz, one array per third-octave band of the vibration field;
//     v_rms_m_per_s_overall, the root of the sum of the bands' mean squares), "component" (0 rail,
//     1 sleeper, 2 wheel) and "field_point" (the index of the rail field point, sleeper or wheel the
//     point moves with); the wheels at mid-run.
//   vibration.pvd + vibration_frames/vibration_NNNN.vtu (time domain, with the animation): the
//     mesh at `frames` instants spread evenly over the run, its points carrying "displacement_m"
//     (the vector to give ParaView's Warp By Vector) and "velocity_m_per_s", both vertical; the
//     wheels where they are at that instant.
// Each cross-section moves rigidly with its field point (the model's rail is a beam: vertical
// motion only). The displacement is the time integral of the recorded velocity from the run's
// start (trapezoidal, at the recording rate), i.e. relative to the static equilibrium there.
#pragma once

#include <string>
#include <vector>

#include "railnoise/field/vibration_field.hpp"
#include "railnoise/output/vtk_mesh.hpp"

namespace railnoise::output::vtk {

// Where the wheels are: x = start_x_m + speed_m_per_s * t.
struct WheelMotion {
  std::vector<double> start_x_m;  // at t = 0, one per wheel of the field
  double speed_m_per_s = 0;
};

// The whole VTK XML text of one UnstructuredGrid file (vibration.vtu) of the scene with the
// field's band RMS velocities.
std::string band_rms_vtu(const Scene& scene, const field::VibrationField& field);

// The frame instants (sample indices) of an animation of `frames` frames from `samples` samples:
// the first and last sample and the rest evenly between (fewer when the run has fewer samples).
std::vector<std::size_t> frame_samples(std::size_t samples, int frames);

// Writes vibration.vtu (wheels at mid-run) and, with histories and frames > 0, vibration.pvd and
// its frames; returns the names written (relative to dir).
std::vector<std::string> write_vibration_vtk(const std::string& dir, const Scene& scene, const WheelMotion& wheels,
                                             const field::VibrationField& field,
                                             const field::VelocityHistories* histories, int frames);

}  // namespace railnoise::output::vtk
