// How large a rendered frame is and how much it writes, from the grid and the
// swarm: a 3x3 grid of 2 UAVs and a 64x64 grid of 64 UAVs both read. Cells
// keep a size between kMinCellPx and kMaxCellPx; below kCountsCellPx the visit
// counts no longer fit in a cell and revisited cells are shaded instead; above
// kCompactUavs UAVs the legend moves below the map in columns, each UAV's
// number is written at its start, and failures are listed in the legend
// rather than labelled on the map (docs/commands.md, the `render` row).
#pragma once

namespace swarmrl::cli {

struct FrameLayout {
  static constexpr double kMinCellPx = 11, kMaxCellPx = 40, kCountsCellPx = 22;
  static constexpr int kCompactUavs = 8;

  double cell_px = kMaxCellPx;
  int width_px = 0, height_px = 0;  // the image
  int tic_step = 1;                 // axis labels every tic_step cells
  bool counts = true;               // visit counts written in the cells
  bool compact = false;             // large swarm (see above)
  int key_rows = 0;                 // compact: legend rows (gnuplot adds columns)
  // In cells: the border margin that holds the wind arrows, the arrows'
  // spacing and their length for a unit wind.
  double margin = 1.6, arrow_every = 2, arrow_length = 0.8;
  // Path line width and point size, start and crash marker sizes.
  double line_width = 3, point_size = 0.6, marker_size = 3;
};

// `scale` shrinks the whole image (the GIF's frames are 0.9 of the PNG).
FrameLayout frame_layout(int width, int height, int num_uavs, int legend_extras, double scale);

}  // namespace swarmrl::cli
