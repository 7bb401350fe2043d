// Image files of any format OpenCV reads (PNG, JPEG, TIFF, BMP, PGM...): photos to detect
// markers in or calibrate from, and drawings the user names. OpenCV's image codecs are loaded
// from otslam's module libotslam_image_codecs.so the first time a file is read or written this
// way (core/util/plugin.h), so that a simulated run, which reads no photos, never loads them.
// PNG pictures otslam makes itself are encoded by io/png.h.
#pragma once

#include <filesystem>
#include <opencv2/core/mat.hpp>

namespace otslam::io {

// cv::imread's result with its flags (cv::IMREAD_GRAYSCALE, ...): empty when the file is
// missing or not an image. Throws std::runtime_error when the codecs module cannot be loaded.
cv::Mat ReadImage(const std::filesystem::path& file, int imread_flags);

// cv::imwrite: the format from the file's extension; false when it cannot be written. Throws
// std::runtime_error when the codecs module cannot be loaded.
bool WriteImage(const std::filesystem::path& file, const cv::Mat& image);

}  // namespace otslam::io
