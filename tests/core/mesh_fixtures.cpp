#include "mesh_fixtures.h"

#include <QFile>
#include <QTextStream>
#include <cstring>

namespace specscan::tests {
namespace {

void writeText(const QString& path, const QString& text) {
  writeBytes(path, text.toUtf8());
}

template <typename T>
void put(QByteArray& out, T value) {
  char buf[sizeof(T)];
  std::memcpy(buf, &value, sizeof(T));
  out.append(buf, sizeof(T));
}

// Positions (float) then indices (uint16) as one little-endian buffer, for glTF/GLB.
QByteArray gltfBuffer(const core::Mesh& m) {
  QByteArray buf;
  for (const auto& v : m.vertices) {
    put<float>(buf, static_cast<float>(v.x()));
    put<float>(buf, static_cast<float>(v.z()));
    put<float>(buf, static_cast<float>(-v.y()));
  }
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) put<uint16_t>(buf, static_cast<uint16_t>(t[k]));
  while (buf.size() % 4) buf.append('\0');
  return buf;
}

QString gltfJson(const core::Mesh& m, int bufferBytes, const QString& uri) {
  Eigen::Vector3d lo(1e30, 1e30, 1e30), hi(-1e30, -1e30, -1e30);
  for (const auto& v : m.vertices) {
    const Eigen::Vector3d g(v.x(), v.z(), -v.y());
    lo = lo.cwiseMin(g);
    hi = hi.cwiseMax(g);
  }
  const int posBytes = static_cast<int>(m.vertices.size() * 12);
  const int idxBytes = static_cast<int>(m.triangles.size() * 6);
  QString json =
      QString(R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
              R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
              R"("buffers":[{"byteLength":%1%2}],)"
              R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":%3,"target":34962},)"
              R"({"buffer":0,"byteOffset":%3,"byteLength":%4,"target":34963}],)"
              R"("accessors":[{"bufferView":0,"componentType":5126,"count":%5,"type":"VEC3",)"
              R"("min":[%6,%7,%8],"max":[%9,%10,%11]},)"
              R"({"bufferView":1,"componentType":5123,"count":%12,"type":"SCALAR"}]})")
          .arg(bufferBytes)
          .arg(uri.isEmpty() ? QString() : QString(R"(,"uri":"%1")").arg(uri))
          .arg(posBytes)
          .arg(idxBytes)
          .arg(m.vertices.size())
          .arg(lo.x())
          .arg(lo.y())
          .arg(lo.z())
          .arg(hi.x())
          .arg(hi.y())
          .arg(hi.z())
          .arg(m.triangles.size() * 3);
  return json;
}

uint32_t crc32(const QByteArray& data) {
  uint32_t crc = 0xFFFFFFFFu;
  for (unsigned char byte : data) {
    crc ^= byte;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

// A minimal ZIP writer (method 0, stored): enough for a 3MF package.
QByteArray storedZip(const std::vector<std::pair<QByteArray, QByteArray>>& entries) {
  QByteArray zip, central;
  for (const auto& [name, data] : entries) {
    const uint32_t offset = static_cast<uint32_t>(zip.size());
    const uint32_t crc = crc32(data);
    put<uint32_t>(zip, 0x04034b50);
    put<uint16_t>(zip, 20);
    put<uint16_t>(zip, 0);
    put<uint16_t>(zip, 0);
    put<uint16_t>(zip, 0);
    put<uint16_t>(zip, 0x21);
    put<uint32_t>(zip, crc);
    put<uint32_t>(zip, static_cast<uint32_t>(data.size()));
    put<uint32_t>(zip, static_cast<uint32_t>(data.size()));
    put<uint16_t>(zip, static_cast<uint16_t>(name.size()));
    put<uint16_t>(zip, 0);
    zip.append(name);
    zip.append(data);

    put<uint32_t>(central, 0x02014b50);
    put<uint16_t>(central, 20);
    put<uint16_t>(central, 20);
    put<uint16_t>(central, 0);
    put<uint16_t>(central, 0);
    put<uint16_t>(central, 0);
    put<uint16_t>(central, 0x21);
    put<uint32_t>(central, crc);
    put<uint32_t>(central, static_cast<uint32_t>(data.size()));
    put<uint32_t>(central, static_cast<uint32_t>(data.size()));
    put<uint16_t>(central, static_cast<uint16_t>(name.size()));
    put<uint16_t>(central, 0);
    put<uint16_t>(central, 0);
    put<uint16_t>(central, 0);
    put<uint16_t>(central, 0);
    put<uint32_t>(central, 0);
    put<uint32_t>(central, offset);
    central.append(name);
  }
  const uint32_t centralOffset = static_cast<uint32_t>(zip.size());
  zip.append(central);
  put<uint32_t>(zip, 0x06054b50);
  put<uint16_t>(zip, 0);
  put<uint16_t>(zip, 0);
  put<uint16_t>(zip, static_cast<uint16_t>(entries.size()));
  put<uint16_t>(zip, static_cast<uint16_t>(entries.size()));
  put<uint32_t>(zip, static_cast<uint32_t>(central.size()));
  put<uint32_t>(zip, centralOffset);
  put<uint16_t>(zip, 0);
  return zip;
}

}  // namespace

core::Mesh makeBox(double a, double b, double c) {
  core::Mesh m;
  m.vertices = {{0, 0, 0}, {a, 0, 0}, {a, b, 0}, {0, b, 0}, {0, 0, c}, {a, 0, c}, {a, b, c}, {0, b, c}};
  m.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                 {2, 3, 7}, {2, 7, 6}, {0, 4, 7}, {0, 7, 3}, {1, 2, 6}, {1, 6, 5}};
  m.computeNormals();
  return m;
}

void writeBytes(const QString& path, const QByteArray& bytes) {
  QFile f(path);
  if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate))
    qFatal("cannot write fixture %s", qPrintable(path));
  f.write(bytes);
}

void writeAsciiStl(const QString& path, const core::Mesh& m) {
  QString s = "solid box\n";
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    const auto n = m.faceNormals.empty() ? Eigen::Vector3d(0, 0, 0) : m.faceNormals[t];
    s += QString("  facet normal %1 %2 %3\n    outer loop\n").arg(n.x()).arg(n.y()).arg(n.z());
    for (int k = 0; k < 3; ++k) {
      const auto& v = m.vertices[m.triangles[t][k]];
      s += QString("      vertex %1 %2 %3\n")
               .arg(v.x(), 0, 'g', 17)
               .arg(v.y(), 0, 'g', 17)
               .arg(v.z(), 0, 'g', 17);
    }
    s += "    endloop\n  endfacet\n";
  }
  s += "endsolid box\n";
  writeText(path, s);
}

void writeBinaryStl(const QString& path, const core::Mesh& m) {
  QByteArray out(80, ' ');
  out.replace(0, 12, "binary box  ");
  put<uint32_t>(out, static_cast<uint32_t>(m.triangles.size()));
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    const auto n = m.faceNormals.empty() ? Eigen::Vector3d(0, 0, 0) : m.faceNormals[t];
    for (int k = 0; k < 3; ++k) put<float>(out, static_cast<float>(n[k]));
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 3; ++d) put<float>(out, static_cast<float>(m.vertices[m.triangles[t][k]][d]));
    put<uint16_t>(out, 0);
  }
  writeBytes(path, out);
}

void writeObj(const QString& path, const core::Mesh& m) {
  QString s = "# box\no box\n";
  for (const auto& v : m.vertices) s += QString("v %1 %2 %3\n").arg(v.x()).arg(v.y()).arg(v.z());
  for (const auto& t : m.triangles) s += QString("f %1 %2 %3\n").arg(t[0] + 1).arg(t[1] + 1).arg(t[2] + 1);
  writeText(path, s);
}

void writePlyAscii(const QString& path, const core::Mesh& m) {
  QString s =
      QString(
          "ply\nformat ascii 1.0\nelement vertex %1\nproperty float x\nproperty float y\nproperty float z\n"
          "element face %2\nproperty list uchar int vertex_indices\nend_header\n")
          .arg(m.vertices.size())
          .arg(m.triangles.size());
  for (const auto& v : m.vertices) s += QString("%1 %2 %3\n").arg(v.x()).arg(v.y()).arg(v.z());
  for (const auto& t : m.triangles) s += QString("3 %1 %2 %3\n").arg(t[0]).arg(t[1]).arg(t[2]);
  writeText(path, s);
}

void writePlyBinary(const QString& path, const core::Mesh& m) {
  QByteArray out =
      QString(
          "ply\nformat binary_little_endian 1.0\nelement vertex %1\nproperty float x\nproperty float y\n"
          "property float z\nelement face %2\nproperty list uchar int vertex_indices\nend_header\n")
          .arg(m.vertices.size())
          .arg(m.triangles.size())
          .toLatin1();
  for (const auto& v : m.vertices)
    for (int d = 0; d < 3; ++d) put<float>(out, static_cast<float>(v[d]));
  for (const auto& t : m.triangles) {
    put<uint8_t>(out, 3);
    for (int k = 0; k < 3; ++k) put<int32_t>(out, t[k]);
  }
  writeBytes(path, out);
}

void writeOff(const QString& path, const core::Mesh& m) {
  QString s = QString("OFF\n%1 %2 0\n").arg(m.vertices.size()).arg(m.triangles.size());
  for (const auto& v : m.vertices) s += QString("%1 %2 %3\n").arg(v.x()).arg(v.y()).arg(v.z());
  for (const auto& t : m.triangles) s += QString("3 %1 %2 %3\n").arg(t[0]).arg(t[1]).arg(t[2]);
  writeText(path, s);
}

void writeGltf(const QString& path, const core::Mesh& m) {
  const QByteArray buf = gltfBuffer(m);
  writeText(path, gltfJson(m, buf.size(),
                           "data:application/octet-stream;base64," + QString::fromLatin1(buf.toBase64())));
}

void writeGlb(const QString& path, const core::Mesh& m) {
  const QByteArray bin = gltfBuffer(m);
  QByteArray json = gltfJson(m, bin.size(), QString()).toUtf8();
  while (json.size() % 4) json.append(' ');
  QByteArray out;
  put<uint32_t>(out, 0x46546C67);  // "glTF"
  put<uint32_t>(out, 2);
  put<uint32_t>(out, static_cast<uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  put<uint32_t>(out, static_cast<uint32_t>(json.size()));
  put<uint32_t>(out, 0x4E4F534A);  // "JSON"
  out.append(json);
  put<uint32_t>(out, static_cast<uint32_t>(bin.size()));
  put<uint32_t>(out, 0x004E4942);  // "BIN\0"
  out.append(bin);
  writeBytes(path, out);
}

void writeCollada(const QString& path, const core::Mesh& m, double metresPerUnit) {
  QString positions, indices;
  for (const auto& v : m.vertices) positions += QString("%1 %2 %3 ").arg(v.x()).arg(v.y()).arg(v.z());
  for (const auto& t : m.triangles) indices += QString("%1 %2 %3 ").arg(t[0]).arg(t[1]).arg(t[2]);
  const QString s = QString(R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="unit" meter="%1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="box" name="box"><mesh>
      <source id="box-pos"><float_array id="box-pos-array" count="%2">%3</float_array>
        <technique_common><accessor source="#box-pos-array" count="%4" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common></source>
      <vertices id="box-vtx"><input semantic="POSITION" source="#box-pos"/></vertices>
      <triangles count="%5"><input semantic="VERTEX" source="#box-vtx" offset="0"/><p>%6</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes><visual_scene id="Scene"><node id="n" name="n"><instance_geometry url="#box"/></node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#Scene"/></scene>
</COLLADA>
)")
                        .arg(metresPerUnit)
                        .arg(m.vertices.size() * 3)
                        .arg(positions)
                        .arg(m.vertices.size())
                        .arg(m.triangles.size())
                        .arg(indices);
  writeText(path, s);
}

void write3mf(const QString& path, const core::Mesh& m) {
  QString model = R"(<?xml version="1.0" encoding="UTF-8"?>
<model unit="millimeter" xml:lang="en-US" xmlns="http://schemas.microsoft.com/3dmanufacturing/core/2015/02">
<resources><object id="1" type="model"><mesh><vertices>)";
  for (const auto& v : m.vertices)
    model += QString(R"(<vertex x="%1" y="%2" z="%3"/>)").arg(v.x()).arg(v.y()).arg(v.z());
  model += "</vertices><triangles>";
  for (const auto& t : m.triangles)
    model += QString(R"(<triangle v1="%1" v2="%2" v3="%3"/>)").arg(t[0]).arg(t[1]).arg(t[2]);
  model += R"(</triangles></mesh></object></resources><build><item objectid="1"/></build></model>)";
  const QByteArray types =
      R"(<?xml version="1.0" encoding="UTF-8"?><Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types">)"
      R"(<Default Extension="rels" ContentType="application/vnd.openxmlformats-package.relationships+xml"/>)"
      R"(<Default Extension="model" ContentType="application/vnd.ms-package.3dmanufacturing-3dmodel+xml"/></Types>)";
  const QByteArray rels =
      R"(<?xml version="1.0" encoding="UTF-8"?><Relationships xmlns="http://schemas.openxmlformats.org/package/2006/relationships">)"
      R"(<Relationship Target="/3D/3dmodel.model" Id="rel0" Type="http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel"/></Relationships>)";
  writeBytes(path, storedZip({{"[Content_Types].xml", types},
                              {"_rels/.rels", rels},
                              {"3D/3dmodel.model", model.toUtf8()}}));
}

}  // namespace specscan::tests
