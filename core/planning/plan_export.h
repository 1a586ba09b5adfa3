// Writing a scan plan out: a versioned JSON document, a CSV of the passes and a URScript program for the UR3.
#pragma once

#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/common/result.h"
#include "core/planning/scan_plan.h"

namespace specscan::core {

/// "format" and "version" of the JSON document planToJson() writes. The version goes up when a key changes
/// meaning or disappears; new keys may be added within a version (readers ignore what they do not know).
inline constexpr const char* kPlanJsonFormat = "specscan-plan";
inline constexpr int kPlanJsonVersion = 1;

/// The plan as a JSON document (UTF-8, 2-space indented, trailing newline). Schema, version 1:
///
///     {"format": "specscan-plan", "version": 1, "generator": "SpecScan 0.1.0", "part": "<name>", "units":
///     "m",
///      "params": {gamma_deg, beta_deg, samples, density_per_mm2, seed (sampling), segmentation_seed,
///      strategy
///                 ("paper"|"fast"), max_regions, exterior_mode ("line_ejection"|"ray_cast"),
///                 exterior {polar_steps, azimuth_steps, line_tolerance_deg, rays_per_point, seed},
///                 normals_source ("mesh_interpolated"|"mesh_face"|"pcl"), normal_neighbours,
///                 split_disconnected, scan_direction ("paper_shortest_edge"|"long_axis"),
///                 paper_uniform_split, optics {pixels, pixel_size_m, focal_length_m, f_number,
///                 working_distance_m, max_line_rate_hz,
///                         field_of_view_m, depth_of_view_m},
///                 speed_mps, acceleration_mps2, max_scan_length_m, transfer_speed_mps,
///                 transfer_acceleration_mps2, two_opt, max_two_opt_passes, coverage_samples_per_point},
///      "stats": {N_M, N_E, N_R, N_R_before_split, patches, coverage (the area figure), sample_coverage,
///                path_length_m, nn_path_length_m,
///                scan_time_s, sampling_s, exterior_s, normals_s, segmentation_s, patches_s, tour_s,
///                coverage_s, total_s},
///      "coverage": {fraction, samples, uncovered_points, outside_every_pass, out_of_focus, too_oblique,
///                   not_visible, coverable_fraction (the random check sample: points),
///                   area {fraction, coverable_fraction, exterior_mm2, covered_mm2, uncovered_mm2,
///                         outside_every_pass_mm2, out_of_focus_mm2, too_oblique_mm2, straddling_mm2,
///                         not_visible_mm2, resolution_mm, pieces, uncovered_pieces} (judged on the mesh)},
///      "regions": [{id, size, normal [3], max_angle_deg}],
///      "patches": [{id, region, point_count, normal [3], max_angle_deg, length_m, width_m, depth_m,
///      line_rate_hz,
///                   roi_offset_px, roi_width_px, lines, T_part_patch [16],
///                   camera_start {position [3], rotation_vector [3], matrix [16]}, camera_end {...}}],
///      "tour": {order [], reversed [] (0|1 per position), transfer_m, nn_transfer_m, scan_m, two_opt_moves}}
///
/// Frames: everything in the part frame; a pose's `matrix` is the 4x4 T_part_child, row-major;
/// `rotation_vector` is its axis * angle (rad, norm in [0, pi], as toUrPose()). Camera poses are the patch's
/// own (start -> end along +x); a pass that the tour marks reversed is scanned end -> start with the camera
/// turned 180 deg about its view axis (tourStartPose()). Units: metres, seconds, Hz; angles in degrees where
/// the key says `_deg`. Numbers are written with the shortest digits that read back to the same double (full
/// precision), in the C locale whatever the process locale; a NaN or infinite value is written as null. The
/// point cloud is not part of the document. Never fails; thread-safe.
std::string planToJson(const ScanPlan& plan);

/// Writes planToJson() to `path` atomically (a temporary file in the same folder, fsync, rename), so readers
/// see the old file or the new one, never half of one. kInvalidArgument for an empty path or one ending in
/// '/'; kIoError with the OS's reason (missing folder, read-only, disk full); no file is left behind on
/// failure. Thread-safe.
Result<void> writePlanJson(const ScanPlan& plan, const std::string& path);

/// The passes in tour order as CSV (comma-separated, '\n' line ends, header row first):
///     step,patch,region,reversed,start_x,start_y,start_z,start_rx,start_ry,start_rz,
///     end_x,end_y,end_z,end_rx,end_ry,end_rz,length_m,line_rate_hz,roi_offset_px,roi_width_px,lines
/// step counts from 0; start/end are the camera poses of the pass as scanned (tourStartPose()/tourEndPose()),
/// in the part frame: position in m, rotation vector in rad. Numbers as in planToJson() (non-finite: empty
/// field). Tour entries that name no patch are skipped. Never fails; thread-safe.
std::string planToCsv(const ScanPlan& plan);

/// Writes planToCsv() atomically, as writePlanJson(). kInvalidArgument also when the tour names a patch that
/// does not exist.
Result<void> writePlanCsv(const ScanPlan& plan, const std::string& path);

/// How the URScript program moves between passes.
struct UrScriptOptions {
  /// Approach and retract: before each pass the camera comes to this far behind the run-up start along its
  /// view axis (-z), then moves down to it; after the pass it backs off as far. 0 = go straight from pass to
  /// pass at the working distance (the planner's transfer model). Metres, >= 0.
  double approachClearanceM = 0.02;
};

/// kInvalidArgument naming what makes the plan unfit for planToUrScript(): an empty tour or one naming
/// missing patches, `reversed` not matching `order` in size, non-finite poses or poses further than 100 m
/// from the base, T_base_part / T_flange_camera not rigid, a scan or transfer speed / acceleration not
/// positive
/// (>= 1e-6), a negative clearance.
Result<void> validateForUrScript(const ScanPlan& plan, const Eigen::Isometry3d& T_base_part,
                                 const Eigen::Isometry3d& T_flange_camera,
                                 const UrScriptOptions& options = {});

/// A URScript program (ASCII) a UR controller runs as is: `def specscan_scan():` ... `end`, then
/// `specscan_scan()`. It sets the TCP to the camera (`set_tcp(T_flange_camera)`), so every movel target is a
/// camera pose T_base_camera = T_base_part * T_part_camera as `p[x, y, z, rx, ry, rz]` (m, rotation vector in
/// rad, in the controller's base frame: for ROS users that is `base`, not `base_link`, which is turned 180
/// deg about z). Per pass, in tour order, four movel (two when approachClearanceM == 0):
///   1. transfer to the approach pose (run-up start backed off by the clearance), at the transfer a, v;
///   2. down to the run-up start, at the transfer a, v (skipped with no clearance);
///   3. one linear move from the run-up start to the run-out end at the plan's a and v: the pass lengthened
///   by
///      v^2 / (2a) at each end, so the camera is at constant speed v over the whole pass;
///   4. back off from the run-out end by the clearance (skipped with no clearance).
/// Comment lines name the pass, patch, region, line rate, ROI and line count. Positions with 8 decimals
/// (10 nm), rotation vectors with 8 decimals, a and v with 6. Returns an empty string (which moves nothing)
/// when validateForUrScript() fails. Thread-safe.
std::string planToUrScript(const ScanPlan& plan, const Eigen::Isometry3d& T_base_part,
                           const Eigen::Isometry3d& T_flange_camera, const UrScriptOptions& options = {});

/// Writes planToUrScript() atomically, as writePlanJson(); the errors of validateForUrScript() first.
Result<void> writePlanUrScript(const ScanPlan& plan, const Eigen::Isometry3d& T_base_part,
                               const Eigen::Isometry3d& T_flange_camera, const std::string& path,
                               const UrScriptOptions& options = {});

/// A rigid transform as a UR pose vector [x, y, z, rx, ry, rz]: translation (m) and rotation vector (axis *
/// angle, rad) with norm in [0, pi]. Robust at every angle (0, pi and near pi included); the rotation part is
/// re-orthonormalised first. At exactly pi either of the two equivalent vectors may come out. Thread-safe.
Eigen::Matrix<double, 6, 1> toUrPose(const Eigen::Isometry3d& T);

/// The inverse of toUrPose(); accepts any rotation vector norm (a UR pendant may show norms above pi).
/// Thread-safe.
Eigen::Isometry3d fromUrPose(const Eigen::Matrix<double, 6, 1>& pose);

/// Writes `content` to `path` atomically (temporary file in the same folder with the process umask applied,
/// fsync, rename, fsync of the folder). kInvalidArgument for an empty path or one ending in '/'; kIoError
/// with the OS's reason; nothing is left behind on failure. Thread-safe.
Result<void> writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace specscan::core
