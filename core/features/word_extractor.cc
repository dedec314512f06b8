#include "core/features/word_extractor.h"

#include <chrono>
#include <cmath>
#include <cstring>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "core/features/dense_orb.h"
#include "core/features/texton_filter_bank.h"

namespace curio::features {
namespace {

constexpr int kTextonBandRows = 256;  // rows per texton band: bounds memory on large maps

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::int32_t clamp_coord(float v, int size) {
  return std::clamp(static_cast<std::int32_t>(std::lround(v)), 0, size - 1);
}

}  // namespace

void WordExtractorConfig::validate() const {
  if (!orb && !textons && !hue && !intensity) throw std::invalid_argument("at least one word extractor must be enabled");
  if (texton_stride < 0 || texton_stride > 64) throw std::invalid_argument("texton_stride must be in [0, 64] (0 = auto)");
  if (!(orb_keypoints_per_megapixel > 0) || orb_keypoints_per_megapixel > 1e6)
    throw std::invalid_argument("orb_keypoints_per_megapixel must be in (0, 1e6]");
  if (orb_dense_step < 0 || orb_dense_step > 256)
    throw std::invalid_argument("orb_dense_step must be in [0, 256] px (0 = no dense ORB words)");
  if (orb_dense_scales < 1 || orb_dense_scales > 4) throw std::invalid_argument("orb_dense_scales must be in [1, 4]");
  if (colour_stride < 1 || colour_stride > 64) throw std::invalid_argument("colour_stride must be in [1, 64]");
  if (hue_bins < 2 || hue_bins > 360) throw std::invalid_argument("hue_bins must be in [2, 360]");
  if (intensity_bins < 2 || intensity_bins > 256) throw std::invalid_argument("intensity_bins must be in [2, 256]");
  if (!(min_saturation >= 0 && min_saturation <= 1)) throw std::invalid_argument("min_saturation must be in [0, 1]");
}

int WordExtractorConfig::effective_texton_stride(int width, int height) const {
  if (texton_stride > 0) return texton_stride;
  return static_cast<std::int64_t>(width) * height > 4'000'000 ? 2 : 1;
}

const VocabularyLayout::Block* VocabularyLayout::find(const std::string& name) const {
  for (const auto& b : blocks)
    if (b.name == name) return &b;
  return nullptr;
}

VocabularyLayout vocabulary_layout(const WordExtractorConfig& config, const Dictionaries& dictionaries) {
  VocabularyLayout layout;
  VocabId next = 0;
  const auto add = [&](const std::string& name, int size) {
    layout.blocks.push_back({name, next, static_cast<VocabId>(size)});
    next += static_cast<VocabId>(size);
  };
  if (config.orb) {
    if (!dictionaries.orb || dictionaries.orb->size() == 0) throw std::invalid_argument("ORB words need an ORB dictionary");
    add("orb", dictionaries.orb->size());
  }
  if (config.textons) {
    if (!dictionaries.textons || dictionaries.textons->size() == 0)
      throw std::invalid_argument("texton words need a texton dictionary");
    if (dictionaries.textons->dims != kTextonDims)
      throw std::invalid_argument("the texton dictionary has " + std::to_string(dictionaries.textons->dims) +
                                  " dimensions; this filter bank produces " + std::to_string(kTextonDims));
    add("texton", dictionaries.textons->size());
  }
  if (config.hue) add("hue", config.hue_bins);
  if (config.intensity) add("intensity", config.intensity_bins);
  return layout;
}

std::vector<OrbDescriptor> orb_descriptors(const cv::Mat& bgr, int max_keypoints, std::vector<cv::Point>* where) {
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  auto orb = cv::ORB::create(std::max(1, max_keypoints), 1.2f, 8, 31, 0, 2, cv::ORB::HARRIS_SCORE, 31, 20);
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  orb->detectAndCompute(grey, cv::noArray(), keypoints, descriptors);
  std::vector<OrbDescriptor> out(keypoints.size());
  for (std::size_t i = 0; i < keypoints.size(); ++i) std::memcpy(out[i].data(), descriptors.ptr(static_cast<int>(i)), 32);
  if (where) {
    where->resize(keypoints.size());
    for (std::size_t i = 0; i < keypoints.size(); ++i)
      (*where)[i] = {clamp_coord(keypoints[i].pt.x, bgr.cols), clamp_coord(keypoints[i].pt.y, bgr.rows)};
  }
  return out;
}

std::vector<std::vector<float>> texton_samples(const cv::Mat& bgr, int stride) {
  std::vector<std::vector<float>> dims(kTextonDims);
  TextonWorkspace ws;
  for (int y0 = 0; y0 < bgr.rows; y0 += kTextonBandRows) {
    const int y1 = std::min(bgr.rows, y0 + kTextonBandRows);
    const auto& planes = texton_responses(bgr, y0, y1, ws);
    for (int y = y0; y < y1; ++y) {
      if (y % stride) continue;
      for (int d = 0; d < kTextonDims; ++d) {
        const float* row = planes[d].ptr<float>(y - y0);
        for (int x = 0; x < bgr.cols; x += stride) dims[d].push_back(row[x]);
      }
    }
  }
  return dims;
}

ExtractedWords extract_words(const cv::Mat& bgr, const Dictionaries& dictionaries, const WordExtractorConfig& config,
                             const ExtractionProgress& progress) {
  config.validate();
  if (bgr.empty() || bgr.type() != CV_8UC3) throw std::invalid_argument("extract_words needs an 8-bit BGR image");
  ExtractedWords out;
  out.layout = vocabulary_layout(config, dictionaries);
  const auto report = [&](const std::string& name, std::size_t before, std::chrono::steady_clock::time_point t0) {
    out.reports.push_back({name, out.words.size() - before, seconds_since(t0)});
  };
  const double megapixels = static_cast<double>(bgr.cols) * bgr.rows / 1e6;
  // Progress: ORB counts for a tenth, textons for most of the rest.
  const auto tell = [&](double f) {
    if (progress) progress(std::min(1.0, f));
  };

  if (config.orb) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::size_t before = out.words.size();
    const VocabId base = out.layout.find("orb")->begin;
    std::vector<cv::Point> where;
    auto desc = orb_descriptors(
        bgr, static_cast<int>(std::min(1e8, std::ceil(config.orb_keypoints_per_megapixel * megapixels))), &where);
    if (config.orb_dense_step > 0) {
      cv::Mat grey;
      cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
      std::vector<cv::Point> grid_points;
      const auto dense = dense_orb_descriptors(grey, {config.orb_dense_step, config.orb_dense_scales}, &grid_points);
      desc.insert(desc.end(), dense.begin(), dense.end());
      where.insert(where.end(), grid_points.begin(), grid_points.end());
    }
    std::vector<std::uint16_t> ids(desc.size());
    nearest_hamming(dictionaries.orb->centres.front().data(), dictionaries.orb->size(),
                    desc.empty() ? nullptr : desc.front().data(), desc.size(), ids.data());
    for (std::size_t i = 0; i < desc.size(); ++i) out.words.push_back({base + ids[i], where[i].x, where[i].y});
    report("orb", before, t0);
  }
  tell(0.1);

  if (config.textons) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::size_t before = out.words.size();
    const VocabId base = out.layout.find("texton")->begin;
    const TextonDictionary& dict = *dictionaries.textons;
    const auto search = dict.search();
    const int stride = config.effective_texton_stride(bgr.cols, bgr.rows);
    const int band = (kTextonBandRows / stride) * stride;  // bands start on sampled rows
    const std::size_t per_row = (bgr.cols + stride - 1) / stride;
    const std::size_t sampled_rows = (bgr.rows + stride - 1) / stride;
    out.words.reserve(out.words.size() + per_row * sampled_rows);
    std::vector<std::vector<float>> dims(kTextonDims);
    for (auto& d : dims) d.reserve(per_row * ((band + stride - 1) / stride));
    std::vector<const float*> dim_ptrs(kTextonDims);
    std::vector<std::uint16_t> ids;
    TextonWorkspace ws;
    for (int y0 = 0; y0 < bgr.rows; y0 += band) {
      const int y1 = std::min(bgr.rows, y0 + band);
      const auto& planes = texton_responses(bgr, y0, y1, ws);
      std::size_t n = 0;
      for (int d = 0; d < kTextonDims; ++d) dims[d].clear();
      for (int y = y0; y < y1; y += stride)
        for (int d = 0; d < kTextonDims; ++d) {
          const float* row = planes[d].ptr<float>(y - y0);
          const float mean = dict.mean[d], scale = dict.inv_std[d];
          for (int x = 0; x < bgr.cols; x += stride) dims[d].push_back((row[x] - mean) * scale);
        }
      n = dims[0].size();
      for (int d = 0; d < kTextonDims; ++d) dim_ptrs[d] = dims[d].data();
      ids.resize(n);
      nearest_euclidean(search.view(), dim_ptrs.data(), n, ids.data());
      std::size_t i = 0;
      for (int y = y0; y < y1; y += stride)
        for (int x = 0; x < bgr.cols; x += stride) out.words.push_back({base + ids[i++], x, y});
      tell(0.1 + 0.85 * y1 / bgr.rows);
    }
    report("texton", before, t0);
  }

  if (config.hue || config.intensity) {
    const auto t0 = std::chrono::steady_clock::now();
    cv::Mat hsv;
    cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV_FULL);  // H in [0, 256)
    const int min_s = static_cast<int>(std::ceil(config.min_saturation * 255));
    if (config.hue) {
      const std::size_t before = out.words.size();
      const VocabId base = out.layout.find("hue")->begin;
      for (int y = 0; y < bgr.rows; y += config.colour_stride)
        for (int x = 0; x < bgr.cols; x += config.colour_stride) {
          const cv::Vec3b p = hsv.at<cv::Vec3b>(y, x);
          if (p[1] < min_s) continue;
          out.words.push_back({base + static_cast<VocabId>(p[0] * config.hue_bins / 256), x, y});
        }
      report("hue", before, t0);
    }
    if (config.intensity) {
      const std::size_t before = out.words.size();
      const VocabId base = out.layout.find("intensity")->begin;
      for (int y = 0; y < bgr.rows; y += config.colour_stride)
        for (int x = 0; x < bgr.cols; x += config.colour_stride)
          out.words.push_back(
              {base + static_cast<VocabId>(hsv.at<cv::Vec3b>(y, x)[2] * config.intensity_bins / 256), x, y});
      report("intensity", before, t0);
    }
  }
  tell(1.0);
  return out;
}

}  // namespace curio::features
