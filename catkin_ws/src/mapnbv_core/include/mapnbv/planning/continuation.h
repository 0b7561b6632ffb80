#pragma once
// Where the observation is cut off by the images' top or bottom edge, the object may go on.
//
// A robot closer to a tower or a rocket than its height sees a band of it; the completion
// network (trained on whole views) then predicts an object of the band's height, and the view
// space placed around that prediction (centre, d_max, z range) stands too close and too low to
// see the rest: on the development towers and rockets the team's coverage after the first
// decision was 0.56-0.85 against 0.88-0.98 with the true shape (2 robots, round 0;
// results/benchmark_prediction, map_nbv_no_continuation against oracle).
// The map says where this happens: above a cut-off top (below a cut-off bottom) no ray has
// passed, so the space there is unknown, while above a top seen in full the rays that went past
// it made the space free.
#include "mapnbv/common/types.h"
#include "mapnbv/mapping/scene_occupancy.h"

namespace mapnbv {

struct ContinuationConfig {
  // How far the object is assumed to go on past a cut-off top or bottom, x the observed height
  // (0: off, the paper's planner). The next captures show where it really ends: continued
  // points in space they see free are refuted like any prediction there.
  double of_height = 1.0;
  double voxel_size = 0.2;     // metres: the layer's thickness, the step of the continued points
  double ground_height = 0.0;  // a bottom this close (2 voxels) to the ground stands on it
  // Metres: the object's longest side, so its top lies within object_size of the observed
  // bottom and its bottom within object_size of the observed top (0: no such bound).
  double object_size = 0.0;
};

// Points continuing the observed cloud's top (bottom) layer straight up (down), one per voxel
// column of the layer that has space not yet observed right above (below) it, every 2 voxels
// up to of_height x the observed height past it (down at most to the ground; no farther than
// the object's size allows), where at least
// half of the layer has such space and `predicted` does not itself reach that far (a network's
// blur a little past the cut does not count). Empty when nothing is cut off, when of_height is
// 0 or the observation is flatter than 2 voxels. The oracle plans without it: its prediction
// is the whole object.
PointCloud cutOffContinuation(const PointCloud& observed, const PointCloud& predicted, const SceneOccupancy& map,
                              const ContinuationConfig& config);

}  // namespace mapnbv
