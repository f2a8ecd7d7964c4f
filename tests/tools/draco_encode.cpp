// Draco-compresses a triangle mesh for the tests of the glTF reader's
// KHR_draco_mesh_compression path, with Debian's libdraco (the encoder the
// decoder was written against, so the tests' files are what Draco writes).
//
//   draco_encode IN OUT [--quantize BITS]
//
// IN is text: "points triangles normals" (normals 0 or 1), then a line per
// point (x y z, then nx ny nz when normals is 1), then a line per triangle
// (three point indices). OUT receives the compressed bytes; stdout what a
// glTF document of them needs, as JSON, from decoding them again (Draco may
// merge and reorder points): {"ids": {"POSITION": 0, ...}, "points": N,
// "triangles": M, "min": [x, y, z], "max": [x, y, z]} (of the positions).
// BITS 0 (the default) keeps float32 positions as they are (no
// quantization); otherwise positions and normals are quantized to BITS.

#include <cstdio>
#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>

namespace {

int add_float_attribute(draco::Mesh& mesh, draco::GeometryAttribute::Type type, std::size_t points) {
  draco::GeometryAttribute a;
  a.Init(type, nullptr, 3, draco::DT_FLOAT32, false, sizeof(float) * 3, 0);
  return mesh.AddAttribute(a, true, std::uint32_t(points));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 && !(argc == 5 && std::string(argv[3]) == "--quantize")) {
    std::cerr << "usage: draco_encode IN OUT [--quantize BITS]\n";
    return 2;
  }
  const int bits = argc == 5 ? std::atoi(argv[4]) : 0;
  std::ifstream in(argv[1]);
  std::size_t points = 0, triangles = 0;
  int normals = 0;
  if (!(in >> points >> triangles >> normals)) {
    std::cerr << argv[1] << ": no header\n";
    return 1;
  }
  draco::Mesh mesh;
  mesh.set_num_points(std::uint32_t(points));
  const int pos = add_float_attribute(mesh, draco::GeometryAttribute::POSITION, points);
  const int nor = normals ? add_float_attribute(mesh, draco::GeometryAttribute::NORMAL, points) : -1;
  for (std::size_t i = 0; i < points; ++i) {
    float p[3], n[3] = {0, 0, 0};
    in >> p[0] >> p[1] >> p[2];
    if (normals) in >> n[0] >> n[1] >> n[2];
    mesh.attribute(pos)->SetAttributeValue(draco::AttributeValueIndex(std::uint32_t(i)), p);
    if (normals) mesh.attribute(nor)->SetAttributeValue(draco::AttributeValueIndex(std::uint32_t(i)), n);
  }
  for (std::size_t f = 0; f < triangles; ++f) {
    std::uint32_t a, b, c;
    in >> a >> b >> c;
    mesh.AddFace({draco::PointIndex(a), draco::PointIndex(b), draco::PointIndex(c)});
  }
  if (!in) {
    std::cerr << argv[1] << ": fewer points or triangles than its header says\n";
    return 1;
  }
  draco::Encoder encoder;
  if (bits > 0) {
    encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, bits);
    encoder.SetAttributeQuantization(draco::GeometryAttribute::NORMAL, bits);
  }
  draco::EncoderBuffer out;
  const draco::Status s = encoder.EncodeMeshToBuffer(mesh, &out);
  if (!s.ok()) {
    std::cerr << "draco: " << s.error_msg_string() << "\n";
    return 1;
  }
  std::ofstream(argv[2], std::ios::binary).write(out.data(), std::streamsize(out.size()));
  draco::DecoderBuffer back;
  back.Init(out.data(), out.size());
  auto decoded = draco::Decoder().DecodeMeshFromBuffer(&back);
  if (!decoded.ok()) {
    std::cerr << "draco: its own bytes do not decode: " << decoded.status().error_msg_string() << "\n";
    return 1;
  }
  const draco::Mesh& m = *decoded.value();
  const draco::PointAttribute* p = m.GetNamedAttribute(draco::GeometryAttribute::POSITION);
  float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
  for (draco::PointIndex i(0); i < m.num_points(); ++i) {
    float x[3];
    p->ConvertValue<float>(p->mapped_index(i), 3, x);
    for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], x[c]), hi[c] = std::max(hi[c], x[c]);
  }
  std::printf("{\"ids\": {\"POSITION\": %d", int(mesh.attribute(pos)->unique_id()));
  if (normals) std::printf(", \"NORMAL\": %d", int(mesh.attribute(nor)->unique_id()));
  std::printf("}, \"points\": %u, \"triangles\": %u, \"min\": [%.9g, %.9g, %.9g], \"max\": [%.9g, %.9g, %.9g]}\n",
              m.num_points(), m.num_faces(), lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
  return 0;
}
