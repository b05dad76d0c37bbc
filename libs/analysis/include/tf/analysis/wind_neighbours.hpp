#pragma once
// How much an embedding groups points by wind (the claim of thesis Fig. 5.7: readout
// weights cluster by wind magnitude, reservoir states do not), as one number:
//
//   ratio = mean_i |w_i - w_nn(i)|  /  mean_{i != j} |w_i - w_j|
//
// where nn(i) is i's nearest neighbour in the 2-D embedding among the points more than
// `exclusion_s` away in time. Consecutive samples of a flight are neighbours in any
// smooth embedding and share their wind, so without the exclusion every embedding would
// look wind-ordered; with it, only points that come back to the same place at another
// time count. 0: neighbours have equal wind; ~1: wind plays no role.
#include <vector>

#include "tf/tsne/quadtree.hpp"

namespace tf::analysis {

struct WindNeighbourScore {
  double ratio = 0.0;
  double mean_neighbour_difference = 0.0;
  double mean_pair_difference = 0.0;
  int points_scored = 0;  ///< points with at least one neighbour outside the exclusion
};

/// embedding N x 2, wind and time_s of size N. Throws std::invalid_argument on size
/// mismatch. O(N^2).
WindNeighbourScore wind_neighbour_score(const tsne::Embedding& embedding, const std::vector<double>& wind,
                                        const std::vector<double>& time_s, double exclusion_s);

}  // namespace tf::analysis
