/// @file
/// @brief What the viewer's page draws, computed in C++ and handed to the
/// page as one JSON object: the robot's parts and the world's obstacles,
/// the meshes they use (each once, binary and base64), the path as per-link
/// poses at many frames, the ghosts of the start and goal, and each level's
/// roadmap in the workspace.
///
/// Forward kinematics runs here, on the problem's own model, so that the
/// page only interpolates between exact frames: positions linearly and
/// rotations by slerp. Frames between two waypoints come from the full
/// robot's state space (OMPL's interpolate), so SO(2), SO(3) and continuous
/// joints take their short way round, as the planner's motions do.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "qmp/problem/problem.h"

namespace qmp::view {

/// Base64 (RFC 4648, with padding) of raw bytes.
std::string base64(const std::vector<std::uint8_t>& bytes);
/// Base64 of the values as little-endian IEEE-754 Float32, whatever the host.
std::string base64Float32(const std::vector<float>& values);
/// Base64 of the values as little-endian Uint32.
std::string base64Uint32(const std::vector<std::uint32_t>& values);
/// Base64 of the values as little-endian Uint16.
std::string base64Uint16(const std::vector<std::uint16_t>& values);

/// A triangle mesh as the page embeds it: vertices at the same position
/// merged (the page shades by face, so nothing is lost), numbered in the
/// order the triangles first use them (so that a renderer's vertex cache
/// hits more often), and each coordinate quantized to 16 bits over the
/// mesh's bounding box: vertex i is at min + quantized[i] * step, within
/// step / 2 of the original (about 5 um for a link of 30 cm).
struct PageMesh {
  std::size_t triangles{0};
  std::vector<float> min = std::vector<float>(3, 0.0f);
  std::vector<float> step = std::vector<float>(3, 0.0f);
  std::vector<std::uint16_t> quantized;  ///< 3 per vertex
  std::vector<std::uint32_t> indices;    ///< 3 per triangle
};

/// The page's form of a mesh given by its vertices and triangles.
PageMesh pageMesh(const std::vector<Eigen::Vector3d>& vertices,
                  const std::vector<Eigen::Vector3i>& triangles);

struct PageOptions {
  /// Frames per path segment, before the cap; more frames, smoother turns.
  std::size_t framesPerSegment{20};
  /// Cap on the frames of the whole path, which bounds the page's size.
  std::size_t maxFrames{2000};
};

/// The page's data for `result` (the JSON of `qmp plan`) on `problem`,
/// which must have a scene. `source` names the result in error messages
/// (a file name). Problems that do not stop drawing, such as a visual mesh
/// that cannot be read, are appended to `warnings`.
/// @throws InputError naming `source` and the field, for waypoints or
/// roadmap vertices that do not fit the problem's robot.
nlohmann::json pageData(const problem::Problem& problem, const nlohmann::json& result,
                        const std::string& source, std::vector<std::string>& warnings,
                        const PageOptions& options = {});

}  // namespace qmp::view
