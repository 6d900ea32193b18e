#include "report/view_data.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace hexsweep {
namespace {

using json = nlohmann::json;

static_assert(sizeof(uint16_t) == 2 && sizeof(float) == 4, "typed arrays need fixed sizes");

bool little_endian() {
  const uint16_t one = 1;
  unsigned char b;
  std::memcpy(&b, &one, 1);
  return b == 1;
}

template <class T>
json typed(const std::vector<T>& v, const char* type) {
  std::vector<T> copy;
  const std::vector<T>* src = &v;
  if (!little_endian()) {  // JS typed arrays on the page are read as little-endian bytes
    copy = v;
    for (T& x : copy) {
      unsigned char* b = reinterpret_cast<unsigned char*>(&x);
      std::reverse(b, b + sizeof(T));
    }
    src = &copy;
  }
  return {{"type", type}, {"data", base64(src->data(), src->size() * sizeof(T))}};
}

// Index arrays: 16 bits when every id fits.
json ids(const std::vector<long long>& v, bool allow_negative) {
  long long lo = 0, hi = 0;
  for (long long x : v) lo = std::min(lo, x), hi = std::max(hi, x);
  if (lo >= 0 && hi < 65536) return typed(std::vector<uint16_t>(v.begin(), v.end()), "u16");
  if (allow_negative) return typed(std::vector<int32_t>(v.begin(), v.end()), "i32");
  return typed(std::vector<uint32_t>(v.begin(), v.end()), "u32");
}

struct Quantizer {
  Eigen::Vector3d lo, step;
  uint16_t q(double x, int k) const {
    if (step[k] <= 0) return 0;
    return uint16_t(std::clamp(std::lround((x - lo[k]) / step[k]), 0L, 65535L));
  }
  void push(const Eigen::Vector3d& p, std::vector<uint16_t>& out) const {
    for (int k = 0; k < 3; ++k) out.push_back(q(p[k], k));
  }
};

json polylines(const std::vector<Eigen::MatrixX3d>& lines, const Quantizer& qz) {
  std::vector<uint16_t> pts;
  std::vector<uint32_t> offsets{0};
  for (const auto& l : lines) {
    for (Eigen::Index i = 0; i < l.rows(); ++i) qz.push(l.row(i).transpose(), pts);
    offsets.push_back(uint32_t(pts.size() / 3));
  }
  return {{"points", typed(pts, "u16")}, {"offsets", typed(offsets, "u32")}, {"count", lines.size()}};
}

}  // namespace

std::string base64(const void* data, size_t bytes) {
  static const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const unsigned char* b = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((bytes + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes; i += 3) {
    const unsigned v = unsigned(b[i]) << 16 | unsigned(b[i + 1]) << 8 | b[i + 2];
    out += abc[v >> 18], out += abc[(v >> 12) & 63], out += abc[(v >> 6) & 63], out += abc[v & 63];
  }
  if (i + 1 == bytes) {
    const unsigned v = unsigned(b[i]) << 16;
    out += abc[v >> 18], out += abc[(v >> 12) & 63], out += "==";
  } else if (i + 2 == bytes) {
    const unsigned v = unsigned(b[i]) << 16 | unsigned(b[i + 1]) << 8;
    out += abc[v >> 18], out += abc[(v >> 12) & 63], out += abc[(v >> 6) & 63], out += '=';
  }
  return out;
}

json view_data_json(const DisplayMesh& m, const ReportPictures& source, const std::string& table_id) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  auto grow = [&](const Eigen::Vector3d& p) { lo = lo.cwiseMin(p), hi = hi.cwiseMax(p); };
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) grow(m.V.row(i).transpose());
  for (const auto* set : {&m.block_edges, &m.singular_edges})
    for (const auto& l : *set)
      for (Eigen::Index i = 0; i < l.rows(); ++i) grow(l.row(i).transpose());
  if (!(lo.array() <= hi.array()).all()) lo = hi = Eigen::Vector3d::Zero();
  const Quantizer qz{lo, (hi - lo) / 65535.0};

  json j;
  j["origin"] = {lo.x(), lo.y(), lo.z()};
  j["scale"] = {qz.step.x(), qz.step.y(), qz.step.z()};
  j["extent"] = {hi.x() - lo.x(), hi.y() - lo.y(), hi.z() - lo.z()};
  std::vector<uint16_t> pos;
  pos.reserve(size_t(m.V.rows()) * 3);
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) qz.push(m.V.row(i).transpose(), pos);
  j["positions"] = typed(pos, "u16");
  std::vector<long long> poly, block;
  poly.reserve(m.polygons.size() * 4);
  for (size_t p = 0; p < m.polygons.size(); ++p) {
    const auto& f = m.polygons[p];
    for (int k = 0; k < 4; ++k) poly.push_back(f[size_t(k)] >= 0 ? f[size_t(k)] : f[2]);
    block.push_back(p < m.block.size() ? m.block[p] : -1);
  }
  j["polygons"] = ids(poly, false);
  j["block"] = ids(block, true);
  if (!m.value.empty() && m.value.size() == m.polygons.size()) {
    // 1e-4 steps cover scaled Jacobians ([-1, 1]) exactly enough for colours; larger values clamp.
    const double scale = 1e-4;
    std::vector<int16_t> v;
    v.reserve(m.value.size());
    for (double x : m.value)
      v.push_back(int16_t(std::isfinite(x) ? std::clamp(std::lround(x / scale), -32767L, 32767L) : -32767L));
    j["value"] = typed(v, "i16");
    j["value"]["scale"] = scale;
    j["value_name"] = source.value_name.empty() ? "value" : source.value_name;
  }
  j["block_edges"] = polylines(m.block_edges, qz);
  j["singular_edges"] = polylines(m.singular_edges, qz);
  j["faces"] = m.polygons.size();
  j["source_faces"] = m.source_faces;
  j["block_label"] = source.block_label;
  j["table"] = table_id;
  return j;
}

}  // namespace hexsweep
