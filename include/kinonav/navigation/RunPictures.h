#pragma once
/// \file
/// Pictures of a navigation run: the whole run (executed path by speed, global plans, footprints,
/// true-world differences and moving obstacles, goals), one frame per SimulationFrame (the belief,
/// the plan and band being followed, the robot and the moving obstacles at that instant), and a
/// looping animated SVG (SMIL) of the frames over the known map.

#include "kinonav/navigation/NavigatorParams.h"
#include "kinonav/navigation/SimWorld.h"
#include "kinonav/navigation/Simulation.h"
#include "kinonav/render/MapCanvas.h"
#include "kinonav/robot/RobotModel.h"

#include <string>
#include <vector>

namespace kinonav {

struct RunPictureInput {
  const SimWorld* world = nullptr;
  const RobotModel* robot = nullptr;
  const SimulationReport* report = nullptr;
  const std::vector<Trajectory>* plans = nullptr;  ///< Navigator::planHistory()
  std::vector<NavigationGoal> goals;
  StartState start;
  std::string title;
};

/// The whole run on the known map.
MapCanvas runPicture(const RunPictureInput& input, int maxSide = 1000);
/// Frame \p index of input.report->frames.
MapCanvas framePicture(const RunPictureInput& input, std::size_t index, int maxSide = 640);
/// A self-contained SVG that loops through the frames at real speed over \p backgroundPng (a
/// picture of \p background's canvas, embedded as a data URI). Positions use \p background's
/// world-to-picture mapping.
std::string animatedSvg(const RunPictureInput& input, const MapCanvas& background, const std::string& backgroundPng);

/// Writes DIR/run.png, DIR/run.svg, DIR/frames/frame_NNNN.png (every frame), DIR/run.gif (the
/// frames at real speed) and DIR/run_animation.svg; returns the number of frames written.
std::size_t writeRunPictures(const RunPictureInput& input, const std::string& dir);

/// Standard base64 of \p bytes (RFC 4648, with padding).
std::string base64Encode(const std::string& bytes);

}  // namespace kinonav
