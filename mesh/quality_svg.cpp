// The quality report as an SVG plot (mesh/writers.hpp).
#include "mesh/writers.hpp"

#include <algorithm>
#include <array>
#include <ostream>

#include "base/atomic_file.hpp"

namespace featc::mesh {

namespace {

// One bar chart: `bins` over [lo, hi] at (x, y) in a w×h box.
template <std::size_t N>
void svgHistogram(std::ostream& out, const std::array<std::size_t, N>& bins, double lo, double hi,
                  const std::string& label, double x, double y, double w, double h) {
  std::size_t peak = std::max<std::size_t>(1, *std::max_element(bins.begin(), bins.end()));
  double barWidth = w / N;
  out << "<rect x=\"" << x << "\" y=\"" << y << "\" width=\"" << w << "\" height=\"" << h
      << "\" fill=\"none\" stroke=\"#888\"/>\n";
  for (std::size_t i = 0; i < N; ++i) {
    double barHeight = h * static_cast<double>(bins[i]) / static_cast<double>(peak);
    out << "<rect x=\"" << x + i * barWidth + 1 << "\" y=\"" << y + h - barHeight << "\" width=\"" << barWidth - 2
        << "\" height=\"" << barHeight << "\" fill=\"#4a7ab5\"><title>" << bins[i] << "</title></rect>\n";
  }
  for (int tick = 0; tick <= 4; ++tick) {
    double value = lo + (hi - lo) * tick / 4.0;
    out << "<text x=\"" << x + w * tick / 4.0 << "\" y=\"" << y + h + 16 << "\" font-size=\"12\" text-anchor=\"middle\">"
        << value << "</text>\n";
  }
  out << "<text x=\"" << x + w / 2 << "\" y=\"" << y + h + 34 << "\" font-size=\"13\" text-anchor=\"middle\">" << label
      << "</text>\n<text x=\"" << x << "\" y=\"" << y - 6 << "\" font-size=\"11\">max " << peak << " elements</text>\n";
}

}  // namespace

std::optional<std::string> writeQualitySvg(const QualityReport& q, const std::string& title, const std::string& path) {
  return writeAtomically(path, [&](std::ostream& out) {
    out.precision(4);
    out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"860\" height=\"360\" font-family=\"sans-serif\">\n"
        << "<rect width=\"860\" height=\"360\" fill=\"white\"/>\n"
        << "<text x=\"20\" y=\"24\" font-size=\"15\">" << title << ": " << q.elements << " tets, q min " << q.qMin
        << ", 1st percentile " << q.qP1 << ", mean " << q.qMean << ", dihedral " << q.dihedralMin << "&#176; .. "
        << q.dihedralMax << "&#176;</text>\n";
    svgHistogram(out, q.qHistogram, 0.0, 1.0, "volume-length ratio", 40, 60, 360, 230);
    svgHistogram(out, q.dihedralHistogram, 0.0, 180.0, "min and max dihedral angle (degrees)", 460, 60, 360, 230);
    out << "</svg>\n";
  });
}

}  // namespace featc::mesh
