// Pieces of the text and JSON reports shared by the image and the stage reports.
#ifndef FXR_COMPARE_REPORT_PARTS_HPP
#define FXR_COMPARE_REPORT_PARTS_HPP

#include <string>

#include "fxr/compare/image_compare.hpp"
#include "json_writer.hpp"

namespace fxr::compare::detail {

void write_json(JsonWriter& w, const Histogram& h);
void write_json(JsonWriter& w, const ImageDiff& d);
void write_json(JsonWriter& w, const CoverageDiff& d);
void write_json(JsonWriter& w, const DepthDiff& d);
void write_json(JsonWriter& w, const Verdict& v);

std::string histogram_text(const Histogram& h);
std::string text(const ImageDiff& d, const std::string& indent);
std::string text(const CoverageDiff& d, const std::string& indent);
std::string text(const DepthDiff& d, const std::string& indent);
std::string text(const Verdict& v, const std::string& indent);
std::string format_double(double v, int digits = 4);

}  // namespace fxr::compare::detail

#endif  // FXR_COMPARE_REPORT_PARTS_HPP
