#include "cli/SvgWriter.h"

#include "cli/Palette.h"

#include <ctopprm/scene/GateLabeller.h>

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace ctopprm::cli
{
    namespace
    {
        using Point2 = Eigen::Vector2d;

        constexpr double margin = 30.0;
        constexpr double panelWidth = 760.0;
        constexpr double legendWidth = 280.0;

        std::string grey(double fraction)
        {
            const int level = static_cast<int>(225.0 - 150.0 * std::clamp(fraction, 0.0, 1.0));
            char text[16];
            std::snprintf(text, sizeof(text), "#%02x%02x%02x", level, level, level);
            return text;
        }

        std::vector<Point2> convexHull(std::vector<Point2> p)
        {
            std::sort(p.begin(), p.end(), [](const Point2 &a, const Point2 &b) {
                return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
            });
            if (p.size() < 3)
                return p;
            auto cross = [](const Point2 &o, const Point2 &a, const Point2 &b) {
                return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
            };
            std::vector<Point2> hull(2 * p.size());
            std::size_t k = 0;
            for (std::size_t i = 0; i < p.size(); ++i)
            {
                while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0)
                    --k;
                hull[k++] = p[i];
            }
            for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i)
            {
                while (k >= t && cross(hull[k - 2], hull[k - 1], p[i - 1]) <= 0)
                    --k;
                hull[k++] = p[i - 1];
            }
            hull.resize(k - 1);
            return hull;
        }

        /// One view: scene axes (u, v) mapped to a pixel rectangle, v upwards.
        struct View
        {
            int u;
            int v;
            double uMin, vMax, scale, left, top;

            Point2 map(const Eigen::Vector3d &p) const
            {
                return {left + (p[u] - uMin) * scale, top + (vMax - p[v]) * scale};
            }
        };

        class Drawing
        {
        public:
            Drawing(const scene::Scene &scene) : scene_(scene) {}

            void polygon(const View &view, const std::vector<Eigen::Vector3d> &points, const std::string &attrs)
            {
                svg_ << "<polygon points=\"";
                for (const auto &p : points)
                    put(view.map(p));
                svg_ << "\" " << attrs << "/>\n";
            }

            void polyline(const View &view, const std::vector<Eigen::Vector3d> &points, const std::string &attrs)
            {
                svg_ << "<polyline fill=\"none\" points=\"";
                for (const auto &p : points)
                    put(view.map(p));
                svg_ << "\" " << attrs << "/>\n";
            }

            void circle(const Point2 &c, double r, const std::string &attrs)
            {
                svg_ << "<circle cx=\"" << c.x() << "\" cy=\"" << c.y() << "\" r=\"" << r << "\" " << attrs << "/>\n";
            }

            void text(const Point2 &at, const std::string &content, const std::string &attrs)
            {
                svg_ << "<text x=\"" << at.x() << "\" y=\"" << at.y() << "\" " << attrs << ">" << escape(content)
                     << "</text>\n";
            }

            void obstacles(const View &view)
            {
                std::vector<std::pair<double, std::vector<Eigen::Vector3d>>> shapes;
                for (const auto &o : scene_.obstacles)
                    for (auto &shape : outlines(o, view))
                        shapes.push_back(std::move(shape));
                // Low shapes first, so taller ones are drawn over them.
                std::stable_sort(shapes.begin(), shapes.end(),
                                 [](const auto &a, const auto &b) { return a.first < b.first; });
                for (const auto &[shade, outline] : shapes)
                    polygon(view, outline,
                            "fill=\"" + grey(shade) + "\" fill-opacity=\"0.6\" stroke=\"#555\" stroke-width=\"0.3\"");
            }

            void gates(const View &view)
            {
                for (const auto &g : scene_.gates)
                {
                    const auto corners = boxCorners(g.region.min, g.region.max);
                    polygon(view, hullIn(view, corners),
                            "fill=\"none\" stroke=\"#1f3fbf\" stroke-width=\"1.2\" stroke-dasharray=\"4 3\"");
                    text(view.map(g.region.center()) + Point2(3, -3), g.name,
                         "font-size=\"11\" fill=\"#1f3fbf\" font-family=\"sans-serif\"");
                }
            }

            std::string str() const { return svg_.str(); }
            std::ostringstream &raw() { return svg_; }

        private:
            static std::string escape(const std::string &s)
            {
                std::string out;
                for (char c : s)
                    out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
                return out;
            }

            void put(const Point2 &p) { svg_ << p.x() << "," << p.y() << " "; }

            static std::vector<Eigen::Vector3d> boxCorners(const Eigen::Vector3d &lo, const Eigen::Vector3d &hi)
            {
                std::vector<Eigen::Vector3d> c;
                for (int i = 0; i < 8; ++i)
                    c.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
                return c;
            }

            /// The convex outline of \p points seen along the view's hidden axis.
            static std::vector<Eigen::Vector3d> hullIn(const View &view, const std::vector<Eigen::Vector3d> &points)
            {
                std::vector<Point2> flat;
                for (const auto &p : points)
                    flat.emplace_back(p[view.u], p[view.v]);
                std::vector<Eigen::Vector3d> outline;
                for (const auto &q : convexHull(flat))
                {
                    Eigen::Vector3d p = Eigen::Vector3d::Zero();
                    p[view.u] = q.x();
                    p[view.v] = q.y();
                    outline.push_back(p);
                }
                return outline;
            }

            /// How far up (top view) or how far back (elevation) a shape reaches, in [0, 1].
            double shade(const View &view, double topZ, double nearY) const
            {
                if (view.v == 2)
                    return 1.0 - (nearY - scene_.bounds.min.y()) / scene_.bounds.size().y();
                return (topZ - scene_.bounds.min.z()) / scene_.bounds.size().z();
            }

            std::vector<std::pair<double, std::vector<Eigen::Vector3d>>> outlines(const scene::Obstacle &o,
                                                                                  const View &view) const
            {
                std::vector<std::pair<double, std::vector<Eigen::Vector3d>>> result;
                auto add = [&](const std::vector<Eigen::Vector3d> &points) {
                    double top = -1e300;
                    double near = 1e300;
                    for (const auto &p : points)
                    {
                        top = std::max(top, p.z());
                        near = std::min(near, p.y());
                    }
                    result.emplace_back(shade(view, top, near), hullIn(view, points));
                };
                if (const auto *b = std::get_if<scene::Box>(&o))
                {
                    auto corners = boxCorners(-0.5 * b->size, 0.5 * b->size);
                    for (auto &c : corners)
                        c = b->rotation * c + b->center;
                    add(corners);
                }
                else if (const auto *c = std::get_if<scene::Cylinder>(&o))
                    add(ring({c->center.x(), c->center.y()}, c->radius, c->zMin, c->zMax));
                else if (const auto *s = std::get_if<scene::Sphere>(&o))
                {
                    std::vector<Eigen::Vector3d> points;
                    for (int i = 0; i < 32; ++i)
                    {
                        const double a = 2.0 * M_PI * i / 32.0;
                        Eigen::Vector3d p = s->center;
                        p[view.u] += s->radius * std::cos(a);
                        p[view.v] += s->radius * std::sin(a);
                        points.push_back(p);
                    }
                    // The extremes along every axis, for the shade; they lie inside the outline.
                    for (int axis = 0; axis < 3; ++axis)
                        for (double sign : {-1.0, 1.0})
                            points.push_back(s->center + sign * s->radius * Eigen::Vector3d::Unit(axis));
                    add(points);
                }
                else if (const auto *m = std::get_if<scene::Mesh>(&o))
                    for (const auto &t : m->triangles)
                        add({m->vertices[static_cast<std::size_t>(t[0])], m->vertices[static_cast<std::size_t>(t[1])],
                             m->vertices[static_cast<std::size_t>(t[2])]});
                return result;
            }

            static std::vector<Eigen::Vector3d> ring(const Point2 &c, double r, double z0, double z1)
            {
                std::vector<Eigen::Vector3d> points;
                for (int i = 0; i < 32; ++i)
                {
                    const double a = 2.0 * M_PI * i / 32.0;
                    for (double z : {z0, z1})
                        points.emplace_back(c.x() + r * std::cos(a), c.y() + r * std::sin(a), z);
                }
                return points;
            }

            const scene::Scene &scene_;
            std::ostringstream svg_;
        };
    } // namespace

    std::string renderSvg(const scene::Scene &scene, const scene::Query &query, const std::vector<PlannedPath> &paths,
                          const RoadmapOverlay &overlay, const SvgLayers &layers)
    {
        const auto &b = scene.bounds;
        const double scale = panelWidth / b.size().x();
        const View top{0, 1, b.min.x(), b.max.y(), scale, margin, margin + 20.0};
        const double topHeight = b.size().y() * scale;
        std::vector<View> views{top};
        double height = top.top + topHeight + margin;
        if (!scene.planar)
        {
            const View side{0, 2, b.min.x(), b.max.z(), scale, margin, height + 20.0};
            views.push_back(side);
            height = side.top + b.size().z() * scale + margin;
        }
        const double legendHeight = margin + 20.0 + 18.0 * (static_cast<double>(paths.size()) + 3.0);
        height = std::max(height, legendHeight);
        const double width = margin + panelWidth + margin + legendWidth;

        Drawing d(scene);
        auto &svg = d.raw();
        svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
            << "\" viewBox=\"0 0 " << width << " " << height << "\">\n"
            << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
        d.text({margin, margin}, scene.name + " - query " + query.name,
               "font-size=\"15\" font-family=\"sans-serif\" font-weight=\"bold\"");
        for (std::size_t vi = 0; vi < views.size(); ++vi)
        {
            const View &view = views[vi];
            const Eigen::Vector3d lo = b.min;
            Eigen::Vector3d hi = b.max;
            svg << "<rect x=\"" << view.left << "\" y=\"" << view.top << "\" width=\"" << b.size()[view.u] * scale
                << "\" height=\"" << b.size()[view.v] * scale << "\" fill=\"#fbfbf7\" stroke=\"black\"/>\n";
            d.text(view.map({lo.x(), hi.y(), hi.z()}) + Point2(4, 13), vi == 0 ? "top (x-y)" : "side (x-z)",
                   "font-size=\"11\" font-family=\"sans-serif\" fill=\"#444\"");
            d.obstacles(view);
            d.gates(view);
            if (layers.roadmap)
                for (const auto &[i, j] : overlay.edges)
                    d.polyline(view, {overlay.vertices[i].point, overlay.vertices[j].point},
                               "stroke=\"#bbb\" stroke-width=\"0.4\"");
            if (layers.roadmap || layers.clusters)
                for (const auto &v : overlay.vertices)
                {
                    const auto fill =
                        layers.clusters && v.cluster >= 0 ? paletteColour(static_cast<std::size_t>(v.cluster)) : "#888";
                    d.circle(view.map(v.point), 1.8, std::string("fill=\"") + fill + "\"");
                }
            if (layers.clusterGraph)
                for (const auto &[ci, cj] : overlay.clusterEdges)
                    if (ci < overlay.centroids.size() && cj < overlay.centroids.size())
                        d.polyline(view,
                                   {overlay.vertices[overlay.centroids[ci]].point,
                                    overlay.vertices[overlay.centroids[cj]].point},
                                   "stroke=\"#222\" stroke-width=\"1.6\" stroke-dasharray=\"6 3\"");
            if (layers.clusters || layers.clusterGraph)
                for (std::size_t c = 0; c < overlay.centroids.size(); ++c)
                    d.circle(view.map(overlay.vertices[overlay.centroids[c]].point), 5.0,
                             std::string("fill=\"") + paletteColour(c) + "\" stroke=\"black\" stroke-width=\"1.5\"");
            if (layers.paths)
                for (std::size_t p = paths.size(); p-- > 0;)
                    d.polyline(view, paths[p].points,
                               std::string("stroke=\"") + paletteColour(p) +
                                   "\" stroke-width=\"2.6\" stroke-linejoin=\"round\" stroke-opacity=\"0.9\"");
            d.circle(view.map(query.start), 6.0, "fill=\"#2ca02c\" stroke=\"black\"");
            d.circle(view.map(query.goal), 6.0, "fill=\"#d62728\" stroke=\"black\"");
        }
        const double lx = margin + panelWidth + margin;
        double ly = margin + 20.0;
        d.text({lx, ly}, "start (green) to goal (red)", "font-size=\"12\" font-family=\"sans-serif\"");
        ly += 20.0;
        for (std::size_t p = 0; p < paths.size(); ++p, ly += 18.0)
        {
            svg << "<rect x=\"" << lx << "\" y=\"" << ly - 9 << "\" width=\"18\" height=\"4\" fill=\""
                << paletteColour(p) << "\"/>\n";
            char caption[64];
            std::snprintf(caption, sizeof(caption), "%zu: %.2f m, ", p + 1, paths[p].length);
            d.text({lx + 24, ly - 4}, caption + scene::labelText(paths[p].label),
                   "font-size=\"12\" font-family=\"sans-serif\"");
        }
        if (paths.empty())
            d.text({lx, ly}, "no path", "font-size=\"12\" font-family=\"sans-serif\"");
        svg << "</svg>\n";
        return d.str();
    }
} // namespace ctopprm::cli
