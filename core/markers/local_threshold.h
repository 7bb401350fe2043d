// Segmentation for the detector: dark versus light under uneven lighting. One global threshold
// (the thesis's) fails when a lamp brightens one side of the arena; a small-window mean fails
// inside a large black square, whose middle is as bright as its surroundings. Here each tile of
// the image gets the mid-grey of its 3x3-tile neighbourhood when that neighbourhood spans enough
// contrast (it holds an edge), and flat tiles inherit the threshold of the nearest tile that
// has one, so the inside of a square is judged against the edges around it.
#pragma once

#include <opencv2/core/mat.hpp>

namespace otslam::markers {

struct LocalThresholdOptions {
  int tile_px = 4;        // tile side, pixels
  int min_contrast = 24;  // grey levels a 3x3-tile neighbourhood must span to set a threshold
};

// 255 where `grey` (CV_8UC1) is darker than its local threshold, 0 elsewhere. An image with no
// contrast anywhere comes out all 0.
cv::Mat ThresholdDark(const cv::Mat& grey, const LocalThresholdOptions& options);
// The same into `dark`, reusing its buffer when it has the size already (the detector's).
void ThresholdDark(const cv::Mat& grey, const LocalThresholdOptions& options, cv::Mat* dark);

}  // namespace otslam::markers
