#pragma once
/// Chart files: NumPy .npz (readable by numpy.load and dipte.Chart.load_npz) and CSV,
/// both written atomically (a temporary file in the same folder, then a rename), so a
/// failed or interrupted write never leaves a half-written file.
#include <string>

#include "dipte/sweep.hpp"

namespace dipte {

/// Arrays phi, damped_spectral_radius, error_estimate (float64), hill_class (int8),
/// lyapunov (uint8) of the chart's shape; axis_<name> per axis; axis_names; inputs_json.
void write_chart_npz(const ChartResult& chart, const std::string& path);

/// What the hill_class codes mean (StabilityClass as an integer), as chart files say it:
/// "hill_class: 0 stable, 1 unstable, 2 period doubling, 3 boundary", from the class's choice table.
std::string hill_class_legend();

/// What the roll_yaw_class codes mean (RollYawClass as an integer, and the chart's -1), as chart
/// files say it, from the class's choice table.
std::string roll_yaw_class_legend();

/// Whether the chart holds the roll-yaw fields (DipteChartSpec::roll_yaw); InputError when they
/// are not one value per cell. The writers add them after the pitch fields when it does:
/// roll_yaw_class (int8), roll_yaw_spectral_radius and roll_yaw_error_estimate (float64), and in
/// the CSV the legend roll_yaw_class_legend() as a '#' line after hill_class_legend().
bool has_roll_yaw(const ChartResult& chart);

/// The header row (the axes' names, then phi, damped_spectral_radius, error_estimate,
/// hill_class, lyapunov), then '#' comment lines (hill_class_legend() and the inputs as
/// 'key = value'), then one row per cell. numpy.genfromtxt(path, delimiter=",", names=True)
/// and pandas.read_csv(path, comment="#") read it as it is. Doubles with 17 significant
/// digits (they read back exactly).
void write_chart_csv(const ChartResult& chart, const std::string& path);

/// Writes `data` to `path` atomically; throws InputError naming the path and what failed
/// (creating the temporary file, writing it: no space, past a file-size limit, renaming).
/// Only a regular file is replaced: check_output_path first, and again before the rename.
void write_file_atomically(const std::string& path, const std::string& data);

/// Throws InputError naming `path` when it exists (symbolic links followed) and is not a
/// regular file: a directory, a character or block device (/dev/null, /dev/stdout), a FIFO
/// or a socket. Outputs are only ever regular files, never written into a device nor
/// replacing one (docs/charts.md, "Output files").
void check_output_path(const std::string& path);

/// Whether `a` and `b` name one file: the same path once made absolute and resolved
/// (symbolic links, '.', '..'), or, for files that exist, the same device and inode.
bool same_file(const std::string& a, const std::string& b);

}  // namespace dipte
