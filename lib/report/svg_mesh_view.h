#pragma once
// Software rendering of ReportPictures into inline SVG, so report.html shows
// the result without WebGL, network or any viewer: orthographic projection,
// back-face culling, painter's algorithm (far to near) and flat Lambert shading;
// edges are tested against a small depth buffer so hidden ones are drawn faint.
#include <string>

#include "report/report_pictures.h"

namespace hexsweep {

struct SvgViewOptions {
  // Camera direction in the model's principal frame (x: longest bounding-box
  // axis -> screen right, y: second longest -> screen up), degrees.
  double azimuth_deg = 35;
  double elevation_deg = 25;
  int width = 440;   // SVG user units (the page scales it)
  int height = 330;
  enum class Style {
    blocks,        // surface quads coloured by block, with their mesh lines
    base_complex,  // grey surface, block edges (black) and singular edges (red), hidden ones faint
  } style = Style::blocks;
  std::string title;  // <title> of the SVG (escaped)
};

// A picture reduced for display: at most `max_faces` polygons by vertex
// clustering on a uniform grid (the quads themselves when there are fewer).
// Block boundary curves are kept: their vertices cluster only with each other
// and their corners not at all, so colours stay apart and curves stay smooth.
// Quads with quad_value <= 0 (inverted hexes; the first 2000) keep their
// vertices exact, so they are not reduced away; merged duplicates keep the
// smallest value.
struct DisplayMesh {
  Eigen::MatrixX3d V;
  std::vector<std::array<int, 4>> polygons;  // 3 or 4 vertices; a triangle repeats no vertex and has [3] = -1
  std::vector<int> block;
  std::vector<double> value;  // per polygon, from ReportPictures::quad_value (empty when that is)
  std::vector<Eigen::MatrixX3d> block_edges;
  std::vector<Eigen::MatrixX3d> singular_edges;
  long long source_faces = 0;  // quads before reduction
};
DisplayMesh reduce_for_display(const ReportPictures& pictures, int max_faces = 8000);

// One view as a complete <svg> element. An empty picture gives an SVG saying so.
std::string render_mesh_svg(const DisplayMesh& mesh, const SvgViewOptions& options);

// Fill colour of block `id` as "#rrggbb" (distinct hues by the golden ratio; grey for id < 0).
std::string block_colour(int id, double brightness = 1.0);

}  // namespace hexsweep
