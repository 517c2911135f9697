#include "sweep_stages.hpp"

#include "hoplab/engine/byte_codec.hpp"

namespace hoplab::sweep_cell {
namespace {

constexpr std::size_t kPointBytes = 3 * 8 + 1;

void write(ByteWriter& out, const ScannedCell& cell) {
  out.f64(cell.scan.y_min);
  out.f64(cell.scan.y_max);
  out.i32(cell.scan.n);
  out.u64(cell.points.size());
  for (const FixedPoint& p : cell.points) {
    out.f64(p.y);
    out.f64(p.vx);
    out.f64(p.slope);
    out.boolean(p.stable);
  }
}

ScannedCell read(ByteReader& in) {
  ScannedCell cell;
  cell.scan.y_min = in.f64();
  cell.scan.y_max = in.f64();
  cell.scan.n = in.i32();
  cell.points.resize(in.count(kPointBytes));
  for (FixedPoint& p : cell.points) {
    p.y = in.f64();
    p.vx = in.f64();
    p.slope = in.f64();
    p.stable = in.boolean();
  }
  return cell;
}

}  // namespace

StagePayload encode(const ScannedCell& message) {
  ByteWriter out;
  write(out, message);
  return out.take();
}

StagePayload encode(const HeightTask& message) {
  ByteWriter out;
  write(out, message.cell);
  out.i32(message.height);
  return out.take();
}

StagePayload encode(const EdgeTask& message) {
  ByteWriter out;
  write(out, message.cell);
  out.i32(message.edge.fixed_point);
  out.f64(message.edge.inside);
  out.f64(message.edge.outside);
  return out.take();
}

StagePayload encode_label(int label) {
  ByteWriter out;
  out.i32(label);
  return out.take();
}

StagePayload encode_edge(double edge) {
  ByteWriter out;
  out.f64(edge);
  return out.take();
}

ScannedCell decode_scanned(std::string_view bytes) {
  ByteReader in(bytes);
  ScannedCell message = read(in);
  in.expect_end();
  return message;
}

HeightTask decode_height_task(std::string_view bytes) {
  ByteReader in(bytes);
  HeightTask message;
  message.cell = read(in);
  message.height = in.i32();
  in.expect_end();
  return message;
}

EdgeTask decode_edge_task(std::string_view bytes) {
  ByteReader in(bytes);
  EdgeTask message;
  message.cell = read(in);
  message.edge.fixed_point = in.i32();
  message.edge.inside = in.f64();
  message.edge.outside = in.f64();
  in.expect_end();
  return message;
}

int decode_label(std::string_view bytes) {
  ByteReader in(bytes);
  const int label = in.i32();
  in.expect_end();
  return label;
}

double decode_edge(std::string_view bytes) {
  ByteReader in(bytes);
  const double edge = in.f64();
  in.expect_end();
  return edge;
}

}  // namespace hoplab::sweep_cell
