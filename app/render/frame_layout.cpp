#include "app/render/frame_layout.h"

#include <algorithm>
#include <cmath>

namespace swarmrl::cli {

namespace {
constexpr double kMapPx = 760;                         // the map's longer side, when cells allow
constexpr int kMinWidthPx = 1000, kMinHeightPx = 820;  // the small swarm's image, as before
constexpr int kCompactEntryPx = 440, kRowPx = 17;
constexpr int kCompactRows = 24, kMaxColumns = 3;  // legend rows before another column
// Space for the title and tics around the map; the full legend beside it.
constexpr int kFramePx = 90, kSideKeyPx = 400;
}  // namespace

FrameLayout frame_layout(int width, int height, int num_uavs, int legend_extras, double scale) {
  FrameLayout l;
  const int longer = std::max(width, height);
  l.cell_px = std::clamp(kMapPx / longer, FrameLayout::kMinCellPx, FrameLayout::kMaxCellPx);
  l.counts = l.cell_px >= FrameLayout::kCountsCellPx;
  l.compact = num_uavs > FrameLayout::kCompactUavs;
  for (const int step : {1, 2, 5, 10}) {
    l.tic_step = step;
    if (longer <= 20 * step) break;
  }
  // Small cells: wider margin and longer, sparser arrows, so they stay visible.
  const double stretch = std::max(1.0, 30.0 / l.cell_px);
  l.margin = 1.6 * stretch;
  l.arrow_every = std::round(2 * stretch);
  l.arrow_length = 0.8 * stretch;
  const double thin = std::min(1.0, l.cell_px / FrameLayout::kMaxCellPx);
  l.line_width = std::max(1.0, 3 * thin);
  l.point_size = std::max(0.2, 0.6 * thin);
  l.marker_size = std::max(1.2, 3 * thin);

  const int map_w = static_cast<int>(l.cell_px * (width + 2 * l.margin - 1));
  const int map_h = static_cast<int>(l.cell_px * (height + 2 * l.margin - 1));
  int w = 0, h = 0;
  if (l.compact) {
    const int entries = num_uavs + legend_extras;
    const int columns = std::clamp((entries + kCompactRows - 1) / kCompactRows, 1, kMaxColumns);
    l.key_rows = (entries + columns - 1) / columns;
    w = std::max(map_w + kFramePx, columns * kCompactEntryPx + 40);
    h = map_h + kFramePx + (l.key_rows + 3) * kRowPx;
  } else {
    w = map_w + kFramePx + kSideKeyPx;
    h = map_h + kFramePx;
  }
  l.width_px = static_cast<int>(std::max(kMinWidthPx, w) * scale);
  l.height_px = static_cast<int>(std::max(kMinHeightPx, h) * scale);
  return l;
}

}  // namespace swarmrl::cli
