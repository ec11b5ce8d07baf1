#include "mpm/render/planar_drawer.h"

#include <algorithm>

namespace mpm::render {

std::vector<Layer> fixedLayers(const PlanarGeometry& geometry) {
  Layer layer;
  for (const Silhouette& s : geometry.fixed()) layer.items.push_back(s.shape);
  return {layer};
}

std::vector<Layer> pictureLayers(PlanarGeometry& geometry, const View& view,
                                 const Picture& picture) {
  std::vector<Layer> layers;
  const double pixel = 1.0 / view.pixels_per_metre;
  if (!picture.trace.empty()) {
    const std::size_t split = std::min(picture.trace_done, picture.trace.size() - 1);
    const double half_width = 0.5 * style::kTraceWidthPixels * pixel;
    auto xy = [&](std::size_t begin, std::size_t end) {
      std::vector<Point> points;
      for (std::size_t i = begin; i < end; ++i)
        points.push_back({picture.trace[i][0], picture.trace[i][1]});
      return points;
    };
    const std::vector<Point> done = xy(0, split + 1);
    layers.push_back({1.0, {Primitive::polyline(done, half_width, style::kTrace)}});
    if (split + 1 < picture.trace.size()) {
      const std::vector<Point> rest = xy(split, picture.trace.size());
      layers.push_back(
          {style::kFadedOpacity, {Primitive::polyline(rest, half_width, style::kTrace)}});
    }
  }
  if (picture.goal) {
    Rgba region = style::kGoal;
    region.a = style::kGoalRegionAlpha;
    layers.push_back(
        {1.0,
         {Primitive::disc(picture.goal->xy(), picture.goal->radius, region),
          Primitive::disc(picture.goal->xy(), style::kGoalDotPixels * pixel, style::kGoal)}});
  }
  for (const ArmPose& pose : picture.poses) {
    Layer layer{pose.opacity, {}};
    for (const Silhouette& s : geometry.arm(pose.q)) layer.items.push_back(s.shape);
    layers.push_back(std::move(layer));
  }
  return layers;
}

Drawing drawPicture(PlanarGeometry& geometry, const View& view, const Picture& picture) {
  Drawing d;
  d.layers = fixedLayers(geometry);
  for (Layer& l : pictureLayers(geometry, view, picture)) d.layers.push_back(std::move(l));
  return d;
}

PlanarRenderer::PlanarRenderer(std::shared_ptr<const mujoco::Scene> scene, const View& view)
    : geometry_(std::move(scene)), view_(view), background_(view.width, view.height) {
  rasterizeOnto(background_, fixedLayers(geometry_), view_);
}

Image PlanarRenderer::render(const Picture& picture) {
  Image image = background_;
  rasterizeOnto(image, pictureLayers(geometry_, view_, picture), view_);
  return image;
}

}  // namespace mpm::render
