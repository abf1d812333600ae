#include "container/draco_points.h"

#include <draco/compression/decode.h>
#include <draco/compression/expert_encode.h>
#include <draco/point_cloud/point_cloud.h>
#include <draco/point_cloud/point_cloud_builder.h>

namespace ergc::container {

Expected<std::string> draco_encode_points(const std::vector<std::int32_t>& xy) {
  const std::size_t points = xy.size() / 2;
  draco::PointCloudBuilder builder;
  builder.Start(static_cast<draco::PointIndex::ValueType>(points));
  const int attribute = builder.AddAttribute(draco::GeometryAttribute::GENERIC, 2, draco::DT_INT32);
  if (points > 0) builder.SetAttributeValuesForAllPoints(attribute, xy.data(), 0);
  std::unique_ptr<draco::PointCloud> cloud = builder.Finalize(false);
  if (!cloud) return internal_error("draco: cannot build the point cloud");
  draco::ExpertEncoder encoder(*cloud);
  encoder.SetEncodingMethod(draco::POINT_CLOUD_SEQUENTIAL_ENCODING);
  encoder.SetSpeedOptions(0, 0);
  draco::EncoderBuffer buffer;
  const draco::Status status = encoder.EncodeToBuffer(&buffer);
  if (!status.ok()) return internal_error(std::string("draco: ") + status.error_msg());
  return std::string(buffer.data(), buffer.size());
}

std::string draco_decode_points(std::string_view bytes, std::size_t points,
                                std::vector<std::int32_t>* xy) {
  // Draco sizes its buffers by the point count in its header before reading
  // any data, so check the header against what the container promised
  // (bounded by the file size) first: "DRACO", major version 2, a point
  // cloud, sequential encoding, no flags, then the int32 point count.
  if (bytes.size() < 15 || bytes.substr(0, 5) != "DRACO" || bytes[5] != 2 || bytes[7] != 0 ||
      bytes[8] != 0 || bytes[9] != 0 || bytes[10] != 0) {
    return "the point stream is not a sequential Draco point cloud";
  }
  std::uint32_t header_points = 0;
  for (int i = 0; i < 4; ++i) {
    header_points |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[11 + i]))
                     << (8 * i);
  }
  if (header_points != points) return "Draco point count does not match";
  draco::DecoderBuffer buffer;
  buffer.Init(bytes.data(), bytes.size());
  const auto geometry = draco::Decoder::GetEncodedGeometryType(&buffer);
  if (!geometry.ok() || geometry.value() != draco::POINT_CLOUD) {
    return "the point stream is not a Draco point cloud";
  }
  draco::Decoder decoder;
  auto decoded = decoder.DecodePointCloudFromBuffer(&buffer);
  if (!decoded.ok()) return std::string("Draco: ") + decoded.status().error_msg();
  const std::unique_ptr<draco::PointCloud> cloud = std::move(decoded).value();
  if (cloud->num_points() != points) return "Draco point count does not match";
  if (cloud->num_attributes() != 1) return "Draco point cloud has unexpected attributes";
  const draco::PointAttribute* attribute = cloud->attribute(0);
  if (attribute == nullptr || attribute->num_components() != 2 ||
      attribute->data_type() != draco::DT_INT32) {
    return "Draco attribute is not 2D int32";
  }
  xy->assign(points * 2, 0);
  for (std::size_t i = 0; i < points; ++i) {
    const draco::AttributeValueIndex index =
        attribute->mapped_index(draco::PointIndex(static_cast<std::uint32_t>(i)));
    if (index.value() >= attribute->size()) return "Draco attribute index out of range";
    std::int32_t value[2];
    attribute->GetValue(index, value);
    (*xy)[2 * i] = value[0];
    (*xy)[2 * i + 1] = value[1];
  }
  return {};
}

}  // namespace ergc::container
