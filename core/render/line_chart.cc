#include "core/render/line_chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "core/render/palette.h"

namespace curio {
namespace {

constexpr int kWidth = 580, kHeight = 400, kLeft = 64, kRight = 190, kTop = 52, kBottom = 56;

struct Frame {
  double x0, x1, y0, y1;
  bool log_x;
  double px(double x) const {
    const double t = log_x ? (std::log(x) - std::log(x0)) / (std::log(x1) - std::log(x0)) : (x - x0) / (x1 - x0);
    return kLeft + t * (kWidth - kLeft - kRight);
  }
  double py(double y) const { return kTop + (1 - (y - y0) / (y1 - y0)) * (kHeight - kTop - kBottom); }
};

Frame frame_of(const LineChart& c) {
  Frame f{1e300, -1e300, 0, -1e300, c.log_x};
  for (const auto& s : c.series)
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      f.x0 = std::min(f.x0, s.x[i]);
      f.x1 = std::max(f.x1, s.x[i]);
      f.y1 = std::max(f.y1, s.mean[i] + s.spread[i]);
    }
  if (c.reference) f.y1 = std::max(f.y1, *c.reference);
  if (f.x0 > f.x1) f = {1, 2, 0, 1, c.log_x};
  if (f.x0 == f.x1) f.x1 = f.x0 * 2 + 1;
  if (f.log_x && f.x0 <= 0) f.log_x = false;
  f.y1 = f.y1 <= 0 ? 1 : f.y1 * 1.08;
  return f;
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

bool flag(const std::vector<bool>& v, std::size_t i) { return i < v.size() && v[i]; }

std::vector<double> x_ticks(const Frame& f, const LineChart& c) {
  std::vector<double> t;
  for (const auto& s : c.series)
    for (double x : s.x) t.push_back(x);
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end()), t.end());
  if (t.size() > 12) t = {f.x0, f.x1};
  return t;
}

}  // namespace

std::string chart_svg(const std::vector<LineChart>& charts) {
  std::ostringstream out;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth * charts.size() << "\" height=\"" << kHeight
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (std::size_t ci = 0; ci < charts.size(); ++ci) {
    const LineChart& c = charts[ci];
    const Frame f = frame_of(c);
    out << "<g transform=\"translate(" << kWidth * ci << ",0)\">\n";
    out << "<text x=\"" << kLeft << "\" y=\"22\" font-size=\"14\">" << c.title << "</text>\n";
    out << "<line x1=\"" << kLeft << "\" y1=\"" << f.py(0) << "\" x2=\"" << kWidth - kRight << "\" y2=\"" << f.py(0)
        << "\" stroke=\"black\"/>\n<line x1=\"" << kLeft << "\" y1=\"" << kTop << "\" x2=\"" << kLeft << "\" y2=\""
        << f.py(0) << "\" stroke=\"black\"/>\n";
    for (double x : x_ticks(f, c))
      out << "<text x=\"" << f.px(x) << "\" y=\"" << f.py(0) + 16 << "\" text-anchor=\"middle\">" << fmt(x) << "</text>\n";
    for (int i = 0; i <= 4; ++i) {
      const double y = f.y1 * i / 4;
      out << "<text x=\"" << kLeft - 6 << "\" y=\"" << f.py(y) + 4 << "\" text-anchor=\"end\">" << fmt(std::round(y * 100) / 100)
          << "</text>\n<line x1=\"" << kLeft << "\" y1=\"" << f.py(y) << "\" x2=\"" << kWidth - kRight << "\" y2=\""
          << f.py(y) << "\" stroke=\"#ddd\"/>\n";
    }
    out << "<text x=\"" << (kLeft + kWidth - kRight) / 2 << "\" y=\"" << kHeight - 16 << "\" text-anchor=\"middle\">"
        << c.x_label << "</text>\n<text transform=\"translate(16," << (kTop + kHeight - kBottom) / 2
        << ") rotate(-90)\" text-anchor=\"middle\">" << c.y_label << "</text>\n";
    for (std::size_t si = 0; si < c.series.size(); ++si) {
      const ChartSeries& s = c.series[si];
      const std::string colour = hex(label_colour(static_cast<int>(si)));
      out << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\" points=\"";
      for (std::size_t i = 0; i < s.x.size(); ++i) out << f.px(s.x[i]) << ',' << f.py(s.mean[i]) << ' ';
      out << "\"/>\n";
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        out << "<line x1=\"" << f.px(s.x[i]) << "\" y1=\"" << f.py(s.mean[i] - s.spread[i]) << "\" x2=\""
            << f.px(s.x[i]) << "\" y2=\"" << f.py(s.mean[i] + s.spread[i]) << "\" stroke=\"" << colour << "\"/>\n";
        if (flag(s.hollow, i))
          out << "<circle cx=\"" << f.px(s.x[i]) << "\" cy=\"" << f.py(s.mean[i])
              << "\" r=\"4\" fill=\"white\" stroke-width=\"1.5\" stroke=\"" << colour << "\"/>\n";
        else
          out << "<circle cx=\"" << f.px(s.x[i]) << "\" cy=\"" << f.py(s.mean[i]) << "\" r=\"3.5\" fill=\"" << colour
              << "\"/>\n";
        if (flag(s.star, i))
          out << "<text x=\"" << f.px(s.x[i]) << "\" y=\"" << f.py(s.mean[i] + s.spread[i]) - 4
              << "\" text-anchor=\"middle\" font-size=\"16\" fill=\"" << colour << "\">*</text>\n";
      }
      out << "<rect x=\"" << kWidth - kRight + 12 << "\" y=\"" << kTop + 18 * si << "\" width=\"12\" height=\"12\" fill=\""
          << colour << "\"/><text x=\"" << kWidth - kRight + 30 << "\" y=\"" << kTop + 18 * si + 11 << "\">" << s.name
          << "</text>\n";
    }
    const double legend_end = kTop + 18.0 * c.series.size();
    if (c.reference) {
      out << "<line x1=\"" << kLeft << "\" y1=\"" << f.py(*c.reference) << "\" x2=\"" << kWidth - kRight << "\" y2=\""
          << f.py(*c.reference) << "\" stroke=\"#555\" stroke-dasharray=\"6,4\"/>\n";
      out << "<line x1=\"" << kWidth - kRight + 10 << "\" y1=\"" << legend_end + 6 << "\" x2=\"" << kWidth - kRight + 26
          << "\" y2=\"" << legend_end + 6 << "\" stroke=\"#555\" stroke-dasharray=\"4,2\"/><text x=\""
          << kWidth - kRight + 30 << "\" y=\"" << legend_end + 10 << "\">" << c.reference_label << " "
          << fmt(std::round(*c.reference * 100) / 100) << "</text>\n";
    }
    if (!c.note.empty()) {
      // Wrapped at its first ';' so it fits the legend column.
      const auto cut = c.note.find(';');
      out << "<text x=\"" << kWidth - kRight + 10 << "\" y=\"" << legend_end + 30 << "\" font-size=\"10\">"
          << c.note.substr(0, cut) << "</text>\n";
      if (cut != std::string::npos)
        out << "<text x=\"" << kWidth - kRight + 10 << "\" y=\"" << legend_end + 44 << "\" font-size=\"10\">"
            << c.note.substr(cut + 2) << "</text>\n";
    }
    out << "</g>\n";
  }
  out << "</svg>\n";
  return out.str();
}

std::string chart_png(const std::vector<LineChart>& charts) {
  cv::Mat img(kHeight, kWidth * static_cast<int>(charts.size()), CV_8UC3, cv::Scalar(255, 255, 255));
  const auto text = [&](const std::string& s, cv::Point at, double scale = 0.42) {
    cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  };
  for (std::size_t ci = 0; ci < charts.size(); ++ci) {
    const LineChart& c = charts[ci];
    const Frame f = frame_of(c);
    const int ox = kWidth * static_cast<int>(ci);
    const auto P = [&](double x, double y) {
      return cv::Point(ox + static_cast<int>(f.px(x)), static_cast<int>(f.py(y)));
    };
    text(c.title, {ox + kLeft, 22}, 0.5);
    for (int i = 0; i <= 4; ++i) {
      const double y = f.y1 * i / 4;
      cv::line(img, {ox + kLeft, static_cast<int>(f.py(y))}, {ox + kWidth - kRight, static_cast<int>(f.py(y))},
               cv::Scalar(221, 221, 221));
      text(fmt(std::round(y * 100) / 100), {ox + 8, static_cast<int>(f.py(y)) + 4});
    }
    cv::line(img, {ox + kLeft, static_cast<int>(f.py(0))}, {ox + kWidth - kRight, static_cast<int>(f.py(0))},
             cv::Scalar(0, 0, 0));
    cv::line(img, {ox + kLeft, kTop}, {ox + kLeft, static_cast<int>(f.py(0))}, cv::Scalar(0, 0, 0));
    for (double x : x_ticks(f, c)) text(fmt(x), {P(x, 0).x - 8, P(x, 0).y + 16});
    text(c.x_label, {ox + (kLeft + kWidth - kRight) / 2 - 40, kHeight - 16});
    text(c.y_label, {ox + 8, kTop - 14});
    for (std::size_t si = 0; si < c.series.size(); ++si) {
      const ChartSeries& s = c.series[si];
      const Rgb rgb = label_colour(static_cast<int>(si));
      const cv::Scalar colour(rgb.b, rgb.g, rgb.r);
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (i > 0) cv::line(img, P(s.x[i - 1], s.mean[i - 1]), P(s.x[i], s.mean[i]), colour, 2, cv::LINE_AA);
        cv::line(img, P(s.x[i], s.mean[i] - s.spread[i]), P(s.x[i], s.mean[i] + s.spread[i]), colour, 1, cv::LINE_AA);
        if (flag(s.hollow, i)) {
          cv::circle(img, P(s.x[i], s.mean[i]), 4, cv::Scalar(255, 255, 255), cv::FILLED, cv::LINE_AA);
          cv::circle(img, P(s.x[i], s.mean[i]), 4, colour, 2, cv::LINE_AA);
        } else {
          cv::circle(img, P(s.x[i], s.mean[i]), 4, colour, cv::FILLED, cv::LINE_AA);
        }
        if (flag(s.star, i)) {
          const cv::Point at = P(s.x[i], s.mean[i] + s.spread[i]);
          cv::putText(img, "*", {at.x - 5, at.y - 2}, cv::FONT_HERSHEY_SIMPLEX, 0.7, colour, 2, cv::LINE_AA);
        }
      }
      cv::rectangle(img, cv::Rect(ox + kWidth - kRight + 12, kTop + 18 * static_cast<int>(si), 12, 12), colour, cv::FILLED);
      text(s.name, {ox + kWidth - kRight + 30, kTop + 18 * static_cast<int>(si) + 11});
    }
    const int legend_end = kTop + 18 * static_cast<int>(c.series.size());
    if (c.reference) {
      const int y = static_cast<int>(f.py(*c.reference));
      for (int x = ox + kLeft; x < ox + kWidth - kRight; x += 10)
        cv::line(img, {x, y}, {std::min(x + 6, ox + kWidth - kRight), y}, cv::Scalar(85, 85, 85), 1, cv::LINE_AA);
      cv::line(img, {ox + kWidth - kRight + 10, legend_end + 6}, {ox + kWidth - kRight + 16, legend_end + 6},
               cv::Scalar(85, 85, 85));
      cv::line(img, {ox + kWidth - kRight + 20, legend_end + 6}, {ox + kWidth - kRight + 26, legend_end + 6},
               cv::Scalar(85, 85, 85));
      text(c.reference_label + " " + fmt(std::round(*c.reference * 100) / 100),
           {ox + kWidth - kRight + 30, legend_end + 10});
    }
    if (!c.note.empty()) {
      // Wrapped at its first ';' so it fits the legend column.
      const auto cut = c.note.find(';');
      text(c.note.substr(0, cut), {ox + kWidth - kRight + 10, legend_end + 30}, 0.34);
      if (cut != std::string::npos) text(c.note.substr(cut + 2), {ox + kWidth - kRight + 10, legend_end + 44}, 0.34);
    }
  }
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", img, png)) throw std::runtime_error("cannot encode a chart as PNG");
  return {png.begin(), png.end()};
}

}  // namespace curio
