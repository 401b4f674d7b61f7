// SPDX-License-Identifier: GPL-3.0-or-later
// The VTK files of a run's results folder (output.vtk; output/vtk.hpp, docs/vtk.md): the scene of
// the model (rail section, rails, sleepers, wheels) and the solution's vibration field.
#pragma once

#include <string>
#include <vector>

#include "railnoise/output/vtk.hpp"
#include "railnoise/pipeline/pipeline.hpp"

namespace railnoise::pipeline {

// Whether the run has a vibration field to draw and output.vtk asks for it (the field points are
// recorded with sound.enabled, or in the frequency domain).
bool writes_vtk(const Model& m);

// The scene of a model's vibration field f.
output::vtk::Scene vtk_scene(const Model& m, const field::VibrationField& f);

// Writes the VTK files into dir when writes_vtk (else nothing); returns their names.
std::vector<std::string> write_vtk(const Model& m, const Solution& s, const std::string& dir);

}  // namespace railnoise::pipeline
