#include "cli/HtmlWriter.h"

#include "cli/Palette.h"

#include <ctopprm/scene/GateLabeller.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace ctopprm::cli
{
    namespace
    {
        using nlohmann::json;

        std::string readFile(const std::string &path)
        {
            std::ifstream in(path, std::ios::binary);
            if (!in)
                throw std::invalid_argument("--html: cannot read " + path +
                                            " (three.js, from Debian's libjs-three package)");
            std::ostringstream text;
            text << in.rdbuf();
            return text.str();
        }

        json point(const Eigen::Vector3d &p)
        {
            return {p.x(), p.y(), p.z()};
        }

        json obstacleJson(const scene::Obstacle &obstacle)
        {
            return std::visit(
                [](const auto &o) -> json {
                    using T = std::decay_t<decltype(o)>;
                    if constexpr (std::is_same_v<T, scene::Box>)
                    {
                        json rotation = json::array();
                        for (int r = 0; r < 3; ++r)
                            for (int c = 0; c < 3; ++c)
                                rotation.push_back(o.rotation(r, c));
                        return {{"type", "box"},
                                {"center", point(o.center)},
                                {"size", point(o.size)},
                                {"rotation", rotation}};
                    }
                    else if constexpr (std::is_same_v<T, scene::Cylinder>)
                        return {{"type", "cylinder"},
                                {"center", {o.center.x(), o.center.y()}},
                                {"radius", o.radius},
                                {"z", {o.zMin, o.zMax}}};
                    else if constexpr (std::is_same_v<T, scene::Sphere>)
                        return {{"type", "sphere"}, {"center", point(o.center)}, {"radius", o.radius}};
                    else
                    {
                        json vertices = json::array();
                        for (const auto &v : o.vertices)
                            vertices.insert(vertices.end(), {v.x(), v.y(), v.z()});
                        json triangles = json::array();
                        for (const auto &t : o.triangles)
                            triangles.insert(triangles.end(), {t[0], t[1], t[2]});
                        return {{"type", "mesh"}, {"vertices", vertices}, {"triangles", triangles}};
                    }
                },
                obstacle);
        }

        json pageData(const scene::Scene &scene, const scene::Query &query, const std::vector<PlannedPath> &paths,
                      const RoadmapOverlay &overlay)
        {
            json obstacles = json::array();
            for (const auto &o : scene.obstacles)
                obstacles.push_back(obstacleJson(o));
            json pathList = json::array();
            for (std::size_t i = 0; i < paths.size(); ++i)
            {
                json points = json::array();
                for (const auto &p : paths[i].points)
                    points.push_back(point(p));
                pathList.push_back({{"length", paths[i].length},
                                    {"label", scene::labelText(paths[i].label)},
                                    {"colour", paletteColour(i)},
                                    {"points", points}});
            }
            json vertices = json::array();
            json clusterOf = json::array();
            for (const auto &v : overlay.vertices)
            {
                vertices.insert(vertices.end(), {v.point.x(), v.point.y(), v.point.z()});
                clusterOf.push_back(v.cluster);
            }
            json edges = json::array();
            for (const auto &[i, j] : overlay.edges)
                edges.insert(edges.end(), {i, j});
            json clusterColours = json::array();
            for (std::size_t c = 0; c < overlay.centroids.size(); ++c)
                clusterColours.push_back(paletteColour(c));
            json clusterEdges = json::array();
            for (const auto &[i, j] : overlay.clusterEdges)
                if (i < overlay.centroids.size() && j < overlay.centroids.size())
                    clusterEdges.insert(clusterEdges.end(), {i, j});
            return {{"scene", scene.name},
                    {"query", query.name},
                    {"bounds", {point(scene.bounds.min), point(scene.bounds.max)}},
                    {"planar", scene.planar},
                    {"planeHeight", scene.planeHeight},
                    {"robotRadius", scene.robotRadius},
                    {"start", point(query.start)},
                    {"goal", point(query.goal)},
                    {"obstacles", obstacles},
                    {"paths", pathList},
                    {"roadmap", {{"vertices", vertices}, {"edges", edges}}},
                    {"clusters", overlay.hasClusters ? json{{"of", clusterOf},
                                                            {"centroids", overlay.centroids},
                                                            {"colours", clusterColours},
                                                            {"edges", clusterEdges}}
                                                     : json()}};
        }

        /// JSON inside <script>: "</" would end the element early, "<\/" is the same JSON.
        std::string jsonInScript(const json &value)
        {
            std::string text = value.dump();
            for (std::size_t at = text.find("</"); at != std::string::npos; at = text.find("</", at + 3))
                text.replace(at, 2, "<\\/");
            return text;
        }

        /// A library inlined as it is: one that contains "</script" cannot be.
        const std::string &scriptText(const std::string &text, const char *what)
        {
            std::string lower(text.size(), ' ');
            std::transform(text.begin(), text.end(), lower.begin(),
                           [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
            if (lower.find("</script") != std::string::npos)
                throw std::invalid_argument(std::string("--html: ") + what +
                                            " contains </script and cannot be inlined");
            return text;
        }

        std::string htmlEscaped(const std::string &text)
        {
            std::string out;
            for (const char c : text)
                switch (c)
                {
                case '&':
                    out += "&amp;";
                    break;
                case '<':
                    out += "&lt;";
                    break;
                case '>':
                    out += "&gt;";
                    break;
                default:
                    out += c;
                }
            return out;
        }

        // Installed before three.js so that anything it reports is seen: the
        // page records every console error and uncaught exception in
        // body[data-errors], and says body[data-status=ready] once drawn.
        constexpr const char *errorHook = R"JS(
window.ctopprmErrors = [];
(function () {
  const record = function (text) {
    window.ctopprmErrors.push(text);
    if (document.body) document.body.dataset.errors = window.ctopprmErrors.join(' | ');
  };
  const consoleError = console.error;
  console.error = function () { record(Array.from(arguments).join(' ')); consoleError.apply(console, arguments); };
  window.addEventListener('error', function (e) { record(String(e.message)); });
})();
)JS";

        constexpr const char *viewer = R"JS(
(function () {
  const data = JSON.parse(document.getElementById('ctopprm-data').textContent);
  const lo = new THREE.Vector3().fromArray(data.bounds[0]);
  const hi = new THREE.Vector3().fromArray(data.bounds[1]);
  const centre = lo.clone().add(hi).multiplyScalar(0.5);
  const size = hi.clone().sub(lo);
  const diagonal = size.length();

  const renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
  renderer.setPixelRatio(window.devicePixelRatio);
  renderer.setSize(window.innerWidth, window.innerHeight);
  renderer.setClearColor(0xffffff);
  document.body.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(45, window.innerWidth / window.innerHeight, diagonal / 1000, diagonal * 10);
  camera.up.set(0, 0, 1);
  const controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.target.copy(centre);
  scene.add(new THREE.AmbientLight(0xffffff, 0.6));
  const sun = new THREE.DirectionalLight(0xffffff, 0.5);
  sun.position.set(0.3, -0.5, 1);
  scene.add(sun);

  const layers = {};
  const layer = function (name) { const g = new THREE.Group(); scene.add(g); layers[name] = g; return g; };

  // Obstacles: translucent, with their edges, so that the paths inside show.
  const obstacles = layer('obstacles');
  const solid = new THREE.MeshLambertMaterial({color: 0x8a97a8, transparent: true, opacity: 0.22, depthWrite: false, side: THREE.DoubleSide});
  const edge = new THREE.LineBasicMaterial({color: 0x56606e, transparent: true, opacity: 0.3});
  const addSolid = function (geometry, matrix) {
    const mesh = new THREE.Mesh(geometry, solid);
    mesh.applyMatrix(matrix);
    obstacles.add(mesh);
    const lines = new THREE.LineSegments(new THREE.EdgesGeometry(geometry, 30), edge);
    lines.applyMatrix(matrix);
    obstacles.add(lines);
  };
  for (const o of data.obstacles) {
    if (o.type === 'box') {
      const r = o.rotation;
      const m = new THREE.Matrix4().set(r[0], r[1], r[2], o.center[0], r[3], r[4], r[5], o.center[1],
                                        r[6], r[7], r[8], o.center[2], 0, 0, 0, 1);
      addSolid(new THREE.BoxBufferGeometry(o.size[0], o.size[1], o.size[2]), m);
    } else if (o.type === 'cylinder') {
      const m = new THREE.Matrix4().makeTranslation(o.center[0], o.center[1], 0.5 * (o.z[0] + o.z[1]));
      m.multiply(new THREE.Matrix4().makeRotationX(Math.PI / 2));
      addSolid(new THREE.CylinderBufferGeometry(o.radius, o.radius, o.z[1] - o.z[0], 24), m);
    } else if (o.type === 'sphere') {
      addSolid(new THREE.SphereBufferGeometry(o.radius, 24, 16),
               new THREE.Matrix4().makeTranslation(o.center[0], o.center[1], o.center[2]));
    } else if (o.type === 'mesh') {
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.Float32BufferAttribute(o.vertices, 3));
      g.setIndex(o.triangles);
      g.computeVertexNormals();
      addSolid(g, new THREE.Matrix4());
    }
  }
  const frame = new THREE.LineSegments(new THREE.EdgesGeometry(new THREE.BoxBufferGeometry(size.x, size.y, size.z)),
                                       new THREE.LineBasicMaterial({color: 0xaaaaaa}));
  frame.position.copy(centre);
  obstacles.add(frame);
  if (data.planar) {
    const plane = new THREE.Mesh(new THREE.PlaneBufferGeometry(size.x, size.y),
      new THREE.MeshBasicMaterial({color: 0x9ecae1, transparent: true, opacity: 0.18, depthWrite: false, side: THREE.DoubleSide}));
    plane.position.set(centre.x, centre.y, data.planeHeight);
    layer('plane').add(plane);
  }

  // Paths, start and goal are drawn over the translucent obstacles.
  // Transparent (at full opacity) puts them in three.js's second pass, after the obstacles.
  const onTop = function (object, order) {
    object.renderOrder = order;
    Object.assign(object.material, {depthTest: false, transparent: true});
    return object;
  };
  const tubeRadius = Math.max(data.robotRadius * 0.3, diagonal / 350);
  const paths = layer('paths');
  data.paths.slice().reverse().forEach(function (p, k) {
    const curve = new THREE.CurvePath();
    for (let i = 0; i + 1 < p.points.length; ++i)
      curve.add(new THREE.LineCurve3(new THREE.Vector3().fromArray(p.points[i]), new THREE.Vector3().fromArray(p.points[i + 1])));
    const tube = new THREE.TubeBufferGeometry(curve, Math.max(64, 16 * p.points.length), tubeRadius, 8, false);
    paths.add(onTop(new THREE.Mesh(tube, new THREE.MeshBasicMaterial({color: p.colour})), 10 + k));
  });
  const marker = function (at, colour) {
    const m = new THREE.Mesh(new THREE.SphereBufferGeometry(data.robotRadius, 24, 16), new THREE.MeshBasicMaterial({color: colour}));
    m.position.fromArray(at);
    return onTop(m, 1000);
  };
  paths.add(marker(data.start, 0x2ca02c));
  paths.add(marker(data.goal, 0x000000));

  // What the planner built.
  const vertices = new THREE.Float32BufferAttribute(data.roadmap.vertices, 3);
  const roadmap = layer('roadmap');
  const edgeGeometry = new THREE.BufferGeometry();
  edgeGeometry.setAttribute('position', vertices);
  edgeGeometry.setIndex(data.roadmap.edges);
  roadmap.add(new THREE.LineSegments(edgeGeometry, new THREE.LineBasicMaterial({color: 0x999999, transparent: true, opacity: 0.35})));
  const pointGeometry = new THREE.BufferGeometry();
  pointGeometry.setAttribute('position', vertices);
  roadmap.add(new THREE.Points(pointGeometry, new THREE.PointsMaterial({color: 0x666666, size: 3, sizeAttenuation: false})));
  if (data.clusters) {
    const colours = [];
    const c = new THREE.Color();
    for (const id of data.clusters.of) {
      c.set(id >= 0 ? data.clusters.colours[id % data.clusters.colours.length] : '#888888');
      colours.push(c.r, c.g, c.b);
    }
    const clustered = new THREE.BufferGeometry();
    clustered.setAttribute('position', vertices);
    clustered.setAttribute('color', new THREE.Float32BufferAttribute(colours, 3));
    const clusters = layer('clusters');
    clusters.add(new THREE.Points(clustered, new THREE.PointsMaterial({size: 5, sizeAttenuation: false, vertexColors: THREE.VertexColors})));
    data.clusters.centroids.forEach(function (v, id) {
      const m = new THREE.Mesh(new THREE.OctahedronBufferGeometry(tubeRadius * 2.5), new THREE.MeshBasicMaterial({color: data.clusters.colours[id]}));
      m.position.fromArray(data.roadmap.vertices, 3 * v);
      clusters.add(m);
    });
    const graph = layer('cluster graph');
    const graphPoints = [];
    for (let i = 0; i + 1 < data.clusters.edges.length; i += 2)
      for (const id of [data.clusters.edges[i], data.clusters.edges[i + 1]])
        graphPoints.push(new THREE.Vector3().fromArray(data.roadmap.vertices, 3 * data.clusters.centroids[id]));
    graph.add(new THREE.LineSegments(new THREE.BufferGeometry().setFromPoints(graphPoints), new THREE.LineBasicMaterial({color: 0x222222})));
  }

  // The panel: title, legend, layer switches and the standard views.
  const panel = document.getElementById('panel');
  const add = function (tag, text, parent) { const e = document.createElement(tag); e.textContent = text; (parent || panel).appendChild(e); return e; };
  add('b', data.scene + ' - query ' + data.query);
  add('div', 'start (green) to goal (black)');
  if (data.paths.length === 0) add('div', 'no path');
  data.paths.forEach(function (p, i) {
    const row = add('div', '');
    const swatch = add('span', '', row);
    swatch.className = 'swatch';
    swatch.style.background = p.colour;
    add('span', (i + 1) + ': ' + p.length.toFixed(2) + ' m, ' + p.label, row);
  });
  const switches = add('div', '');
  switches.className = 'controls';
  const initiallyOn = {obstacles: true, plane: true, paths: true};
  for (const name of Object.keys(layers)) {
    const label = add('label', '', switches);
    const box = document.createElement('input');
    box.type = 'checkbox';
    box.checked = !!initiallyOn[name] || window.location.hash.indexOf('all-layers') >= 0;
    layers[name].visible = box.checked;
    box.addEventListener('change', function () { layers[name].visible = box.checked; render(); });
    label.appendChild(box);
    add('span', name, label);
  }
  const views = {
    top: new THREE.Vector3(0, -0.001, 1),
    front: new THREE.Vector3(0, -1, 0),
    side: new THREE.Vector3(1, 0, 0),
    perspective: new THREE.Vector3(-0.5, -0.7, 0.5)
  };
  const look = function (name) {
    // Far enough for the bounds' sphere to fill the view.
    camera.position.copy(centre).addScaledVector(views[name].clone().normalize(), 0.5 * diagonal / Math.tan(Math.PI / 8));
    controls.target.copy(centre);
    controls.update();
    render();
  };
  const buttons = add('div', '');
  for (const name of Object.keys(views)) add('button', name, buttons).addEventListener('click', function () { look(name); });

  const render = function () { renderer.render(scene, camera); };
  controls.addEventListener('change', render);
  window.addEventListener('resize', function () {
    camera.aspect = window.innerWidth / window.innerHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(window.innerWidth, window.innerHeight);
    render();
  });
  // #picture-only hides the panel, #all-layers switches every layer on,
  // #view=top (front, side) starts in that view.
  const hash = window.location.hash;
  if (hash.indexOf('picture-only') >= 0) panel.style.display = 'none';
  const start = /view=(\w+)/.exec(hash);
  look(start && views[start[1]] ? start[1] : 'perspective');
  document.body.dataset.status = 'ready';
})();
)JS";

        constexpr const char *style =
            "body{margin:0;overflow:hidden;font:13px sans-serif}"
            "#panel{position:absolute;top:8px;left:8px;background:rgba(255,255,255,.88);padding:8px 10px;"
            "border-radius:4px;max-height:90vh;overflow:auto;line-height:1.6}"
            ".swatch{display:inline-block;width:18px;height:5px;vertical-align:middle;margin-right:6px}"
            ".controls label{margin-right:8px}button{margin:2px}";
    } // namespace

    ThreeJs loadThreeJs()
    {
        const std::string dir = CTOPPRM_THREE_JS_DIR;
        return {readFile(dir + "/three.min.js"), readFile(dir + "/examples/js/controls/OrbitControls.js")};
    }

    std::string renderHtml(const scene::Scene &scene, const scene::Query &query, const std::vector<PlannedPath> &paths,
                           const RoadmapOverlay &overlay, const ThreeJs &three)
    {
        std::ostringstream html;
        html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\">\n<title>ctopprm: "
             << htmlEscaped(scene.name + " - " + query.name) << "</title>\n<style>" << style << "</style>\n<script>"
             << errorHook << "</script>\n<script>" << scriptText(three.library, "three.min.js") << "</script>\n<script>"
             << scriptText(three.orbitControls, "OrbitControls.js")
             << "</script>\n</head><body><div id=\"panel\"></div>\n<script id=\"ctopprm-data\" "
                "type=\"application/json\">"
             << jsonInScript(pageData(scene, query, paths, overlay)) << "</script>\n<script>" << viewer
             << "</script>\n</body></html>\n";
        return html.str();
    }
} // namespace ctopprm::cli
