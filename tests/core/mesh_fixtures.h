// Small mesh files written by the tests themselves, one writer per format, plus known bad files.
#pragma once

#include <QString>
#include <vector>

#include "core/mesh/mesh.h"

namespace specscan::tests {

/// Axis-aligned box [0,a]x[0,b]x[0,c] in file units, 8 vertices, 12 outward CCW triangles.
core::Mesh makeBox(double a, double b, double c);

void writeAsciiStl(const QString& path, const core::Mesh& m);
void writeBinaryStl(const QString& path, const core::Mesh& m);
void writeObj(const QString& path, const core::Mesh& m);
void writePlyAscii(const QString& path, const core::Mesh& m);
void writePlyBinary(const QString& path, const core::Mesh& m);
void writeOff(const QString& path, const core::Mesh& m);
/// glTF 2.0 with an embedded base64 buffer. glTF is +Y up: the writer maps SpecScan's (x, y, z) to
/// glTF's (x, z, -y), so a reader that maps back must see the original box.
void writeGltf(const QString& path, const core::Mesh& m);
void writeGlb(const QString& path, const core::Mesh& m);
/// COLLADA 1.4 with <unit meter="metresPerUnit"> and Z_UP.
void writeCollada(const QString& path, const core::Mesh& m, double metresPerUnit);
/// 3MF package (stored ZIP) with unit="millimeter".
void write3mf(const QString& path, const core::Mesh& m);

void writeBytes(const QString& path, const QByteArray& bytes);

}  // namespace specscan::tests
