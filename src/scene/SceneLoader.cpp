#include <ctopprm/scene/SceneLoader.h>

#include <ctopprm/PlannerRegistry.h>

#include "scene/MeshLoader.h"
#include "scene/WallDecomposition.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace ctopprm::scene
{
    namespace
    {
        /// True when \p text is well-formed UTF-8 (no overlong forms, surrogates or values above U+10FFFF).
        bool validUtf8(const std::string &text)
        {
            for (std::size_t i = 0; i < text.size();)
            {
                const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
                const unsigned char c = byte(i);
                const std::size_t length = c < 0x80           ? 1
                                           : (c >> 5) == 0x6  ? 2
                                           : (c >> 4) == 0xe  ? 3
                                           : (c >> 3) == 0x1e ? 4
                                                              : 0;
                if (length == 0 || i + length > text.size())
                    return false;
                std::uint32_t code = length == 1 ? c : c & (0x7f >> length);
                for (std::size_t k = 1; k < length; ++k)
                {
                    if ((byte(i + k) & 0xc0) != 0x80)
                        return false;
                    code = (code << 6) | (byte(i + k) & 0x3f);
                }
                const std::uint32_t shortest[] = {0, 0, 0x80, 0x800, 0x10000};
                if (code < shortest[length] || code > 0x10ffff || (code >= 0xd800 && code <= 0xdfff))
                    return false;
                i += length;
            }
            return true;
        }

        constexpr double degree = M_PI / 180.0;

        /// A YAML node with the key path that led to it, so every error names
        /// the file, the line and the key.
        class Field
        {
        public:
            Field(YAML::Node node, std::string path, const std::string &file)
                : node_(std::move(node)), path_(std::move(path)), file_(file)
            {}

            const std::string &path() const { return path_; }
            int line() const { return node_.Mark().line >= 0 ? node_.Mark().line + 1 : 0; }

            [[noreturn]] void fail(const std::string &message) const
            {
                throw SceneError(file_, line(), path_, message);
            }

            /// Checks this is a map whose keys are all in \p allowed.
            void expectMap(std::initializer_list<const char *> allowed) const
            {
                if (!node_.IsMap())
                    fail("expected a map");
                const std::set<std::string> names(allowed.begin(), allowed.end());
                for (const auto &entry : node_)
                {
                    const auto key = entry.first.as<std::string>();
                    if (names.count(key) == 0)
                    {
                        std::string list;
                        for (const auto &n : names)
                            list += (list.empty() ? "" : ", ") + n;
                        Field(entry.first, childPath(key), file_).fail("unknown key (allowed: " + list + ")");
                    }
                }
            }

            bool has(const std::string &key) const { return node_.IsMap() && node_[key].IsDefined(); }

            Field operator[](const std::string &key) const
            {
                if (!has(key))
                    fail("missing key '" + key + "'");
                return Field(node_[key], childPath(key), file_);
            }

            std::vector<Field> items() const
            {
                if (!node_.IsSequence())
                    fail("expected a list");
                std::vector<Field> list;
                for (std::size_t i = 0; i < node_.size(); ++i)
                    list.emplace_back(node_[i], path_ + "[" + std::to_string(i) + "]", file_);
                return list;
            }

            std::vector<std::pair<std::string, Field>> entries() const
            {
                if (!node_.IsMap())
                    fail("expected a map");
                std::vector<std::pair<std::string, Field>> list;
                for (const auto &entry : node_)
                {
                    const auto key = entry.first.as<std::string>();
                    list.emplace_back(key, Field(entry.second, childPath(key), file_));
                }
                return list;
            }

            std::string text() const
            {
                if (!node_.IsScalar())
                    fail("expected a single value");
                // Names end up in JSON, SVG and HTML, which all need UTF-8.
                if (!validUtf8(node_.Scalar()))
                    fail("is not valid UTF-8");
                return node_.Scalar();
            }

            std::string string() const
            {
                const auto s = text();
                if (s.empty())
                    fail("must not be empty");
                return s;
            }

            double number() const
            {
                const auto s = text();
                std::istringstream in(s);
                in.imbue(std::locale::classic());
                double value = 0.0;
                in >> value;
                if (in.fail() || !(in >> std::ws).eof())
                    fail("expected a number, got '" + s + "'");
                if (!std::isfinite(value))
                    fail("must be finite, got " + s);
                return value;
            }

            double positive() const
            {
                const double v = number();
                if (v <= 0.0)
                    fail("must be positive, got " + text());
                return v;
            }

            double nonNegative() const
            {
                const double v = number();
                if (v < 0.0)
                    fail("must not be negative, got " + text());
                return v;
            }

            int integer() const
            {
                const double v = number();
                if (v != std::floor(v) || std::abs(v) > 1e9)
                    fail("expected an integer, got " + text());
                return static_cast<int>(v);
            }

            Eigen::VectorXd vector(int size) const
            {
                const auto list = items();
                if (static_cast<int>(list.size()) != size)
                    fail("expected " + std::to_string(size) + " numbers, got " + std::to_string(list.size()));
                Eigen::VectorXd v(size);
                for (int i = 0; i < size; ++i)
                    v[i] = list[static_cast<std::size_t>(i)].number();
                return v;
            }

            /// An increasing pair [lo, hi].
            Eigen::Vector2d range() const
            {
                const Eigen::Vector2d r = vector(2);
                if (!(r[0] < r[1]))
                    fail("expected an increasing range [lo, hi]");
                return r;
            }

        private:
            std::string childPath(const std::string &key) const { return path_.empty() ? key : path_ + "." + key; }

            YAML::Node node_;
            std::string path_;
            const std::string &file_;
        };

        int axisIndex(const Field &f)
        {
            const auto s = f.string();
            if (s == "x")
                return 0;
            if (s == "y")
                return 1;
            if (s == "z")
                return 2;
            f.fail("expected x, y or z, got '" + s + "'");
        }

        const char *axisName(int axis)
        {
            return axis == 0 ? "x" : axis == 1 ? "y" : "z";
        }

        Eigen::Matrix3d rotationFromDegrees(const Field &f)
        {
            const Eigen::Vector3d rpy = f.vector(3) * degree;
            return (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                    Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                .toRotationMatrix();
        }

        class Parser
        {
        public:
            Parser(const std::string &file, std::string baseDir) : file_(file), baseDir_(std::move(baseDir)) {}

            Scene parse(const YAML::Node &root)
            {
                const Field top(root, "", file_);
                if (!root.IsMap())
                    top.fail("a scene file must be a map");
                top.expectMap({"name", "description", "space", "plane_height", "bounds", "robot_radius", "resolution",
                               "motion_validator", "obstacles", "gates", "queries", "settings", "classes"});
                scene_.file = file_;
                scene_.name = top["name"].string();
                if (top.has("description"))
                    top["description"].text();
                const auto space = top["space"];
                const auto spaceName = space.string();
                if (spaceName != "planar" && spaceName != "3d")
                    space.fail("expected planar or 3d, got '" + spaceName + "'");
                scene_.planar = spaceName == "planar";
                if (scene_.planar)
                    scene_.planeHeight = top["plane_height"].number();
                else if (top.has("plane_height"))
                    top["plane_height"].fail("only a planar scene has a plane height");
                parseBounds(top["bounds"]);
                scene_.robotRadius = top["robot_radius"].nonNegative();
                if (top.has("resolution"))
                    scene_.resolution = top["resolution"].positive();
                checkScale(top);
                if (top.has("motion_validator"))
                    parseMotionValidator(top["motion_validator"]);
                if (top.has("settings"))
                    applySettings(top["settings"], defaults_);
                if (top.has("obstacles"))
                    for (const auto &f : top["obstacles"].items())
                        parseObstacle(f);
                if (top.has("gates"))
                    for (const auto &f : top["gates"].items())
                        parseGate(f);
                for (const auto &f : top["queries"].items())
                    parseQuery(f);
                if (top.has("classes"))
                    parseClasses(top["classes"]);
                if (scene_.queries.empty())
                    top["queries"].fail("needs at least one query");
                return std::move(scene_);
            }

        private:
            void remember(const Field &f) { scene_.keyLines[f.path()] = f.line(); }

            void parseBounds(const Field &f)
            {
                f.expectMap({"min", "max"});
                scene_.bounds.min = f["min"].vector(3);
                scene_.bounds.max = f["max"].vector(3);
                for (int i = 0; i < 3; ++i)
                    if (!(scene_.bounds.min[i] < scene_.bounds.max[i]))
                        f.fail(std::string("empty bounds along ") + axisName(i) + ": min must be below max");
                if (scene_.planar &&
                    !(scene_.planeHeight >= scene_.bounds.min.z() && scene_.planeHeight <= scene_.bounds.max.z()))
                    f.fail("the plane height is outside the bounds' z range");
            }

            /// The planners work in steps of the resolution across the bounds:
            /// more than 10^6 of them along the diagonal is refused here, where
            /// the file and key can be named, rather than by OMPL or a planner.
            void checkScale(const Field &top) const
            {
                const double diagonal = scene_.bounds.size().norm();
                const Field where = top.has("resolution") ? top["resolution"] : top["bounds"];
                if (!std::isfinite(diagonal))
                    top["bounds"].fail("the bounds' diagonal is not a finite number of metres");
                if (diagonal / scene_.resolution > 1e6)
                    where.fail("the bounds' diagonal (" + formatNumber(diagonal) +
                               " m) is more than 10^6 times the resolution (" + formatNumber(scene_.resolution) +
                               " m)");
            }

            void parseMotionValidator(const Field &f)
            {
                const auto s = f.string();
                const auto check = parseMotionCheck(s);
                if (!check)
                    f.fail("expected swept_sphere, discrete or discrete_uninflated, got '" + s + "'");
                scene_.motionCheck = *check;
            }

            /// Adds the settings of \p f to \p settings, a later value of a name
            /// replacing the earlier one in its place.
            void applySettings(const Field &f, NamedSettings &settings)
            {
                for (const auto &[key, value] : f.entries())
                {
                    const auto text = value.text();
                    try
                    {
                        checkSetting(key, text);
                    }
                    catch (const std::invalid_argument &e)
                    {
                        value.fail(e.what());
                    }
                    const auto same = std::find_if(settings.begin(), settings.end(),
                                                   [&key = key](const auto &entry) { return entry.first == key; });
                    if (same != settings.end())
                        same->second = text;
                    else
                        settings.emplace_back(key, text);
                }
                try
                {
                    checkSettings(settings);
                }
                catch (const std::invalid_argument &e)
                {
                    f.fail(e.what());
                }
            }

            void parseObstacle(const Field &f)
            {
                const auto type = f["type"].string();
                if (type == "box")
                    parseBox(f);
                else if (type == "cylinder")
                {
                    f.expectMap({"type", "center", "radius", "z"});
                    const Eigen::Vector2d z = f["z"].range();
                    scene_.obstacles.emplace_back(Cylinder{f["center"].vector(2), f["radius"].positive(), z[0], z[1]});
                }
                else if (type == "sphere")
                {
                    f.expectMap({"type", "center", "radius"});
                    scene_.obstacles.emplace_back(Sphere{f["center"].vector(3), f["radius"].positive()});
                }
                else if (type == "mesh")
                    parseMesh(f);
                else if (type == "wall")
                    parseWall(f);
                else
                    f["type"].fail("unknown obstacle type '" + type + "' (known: box, cylinder, sphere, mesh, wall)");
            }

            void parseBox(const Field &f)
            {
                if (f.has("min") || f.has("max"))
                {
                    f.expectMap({"type", "min", "max"});
                    const AlignedBox b{f["min"].vector(3), f["max"].vector(3)};
                    if (!(b.min.array() < b.max.array()).all())
                        f.fail("min must be below max along every axis");
                    scene_.obstacles.emplace_back(Box{b.center(), b.size()});
                    return;
                }
                f.expectMap({"type", "center", "size", "rotation"});
                Box box{f["center"].vector(3), f["size"].vector(3)};
                if (!(box.size.array() > 0.0).all())
                    f["size"].fail("every size must be positive");
                if (f.has("rotation"))
                    box.rotation = rotationFromDegrees(f["rotation"]);
                scene_.obstacles.emplace_back(box);
            }

            void parseMesh(const Field &f)
            {
                f.expectMap({"type", "file", "scale", "rotation", "translation"});
                const auto fileField = f["file"];
                const auto path = (std::filesystem::path(baseDir_) / fileField.string()).lexically_normal().string();
                Mesh mesh;
                try
                {
                    mesh = loadMesh(path);
                }
                catch (const std::runtime_error &e)
                {
                    fileField.fail(e.what());
                }
                const double scale = f.has("scale") ? f["scale"].positive() : 1.0;
                const Eigen::Matrix3d rotation =
                    f.has("rotation") ? rotationFromDegrees(f["rotation"]) : Eigen::Matrix3d::Identity();
                const Eigen::Vector3d translation =
                    f.has("translation") ? Eigen::Vector3d(f["translation"].vector(3)) : Eigen::Vector3d::Zero();
                for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
                {
                    auto &v = mesh.vertices[i];
                    v = rotation * (scale * v) + translation;
                    // A vertex at NaN or infinity collides with nothing: refuse it, never fail open.
                    if (!v.allFinite())
                        fileField.fail("vertex " + std::to_string(i + 1) +
                                       " of the mesh is not finite after scale, rotation and translation");
                }
                scene_.obstacles.emplace_back(std::move(mesh));
            }

            void parseWall(const Field &f)
            {
                f.expectMap({"type", "axis", "thickness", "x", "y", "z", "holes"});
                Wall wall;
                wall.axis = axisIndex(f["axis"]);
                const Eigen::Vector2d thickness = f["thickness"].range();
                wall.thicknessMin = thickness[0];
                wall.thicknessMax = thickness[1];
                int slot = 0;
                std::array<const char *, 2> span{};
                for (int a = 0; a < 3; ++a)
                {
                    if (a == wall.axis)
                    {
                        if (f.has(axisName(a)))
                            f[axisName(a)].fail("a wall across " + std::string(axisName(a)) +
                                                " takes its extent there from 'thickness'");
                        continue;
                    }
                    const Eigen::Vector2d r = f[axisName(a)].range();
                    wall.extentMin[slot] = r[0];
                    wall.extentMax[slot] = r[1];
                    span[static_cast<std::size_t>(slot++)] = axisName(a);
                }
                if (f.has("holes"))
                    for (const auto &h : f["holes"].items())
                    {
                        h.expectMap({"gate", span[0], span[1]});
                        const Eigen::Vector2d r0 = h[span[0]].range();
                        const Eigen::Vector2d r1 = h[span[1]].range();
                        wall.holes.push_back({{r0[0], r1[0]}, {r0[1], r1[1]}});
                        if (!h.has("gate"))
                            continue;
                        const auto name = h["gate"].string();
                        checkNewGate(h["gate"], name);
                        scene_.gates.push_back({name, holeVolume(wall, wall.holes.size() - 1)});
                    }
                for (const auto &b : decomposeWall(wall))
                    scene_.obstacles.emplace_back(Box{b.center(), b.size()});
            }

            void checkNewGate(const Field &f, const std::string &name)
            {
                for (const auto &g : scene_.gates)
                    if (g.name == name)
                        f.fail("a gate named '" + name + "' already exists");
            }

            void parseGate(const Field &f)
            {
                f.expectMap({"name", "min", "max"});
                const auto name = f["name"].string();
                checkNewGate(f["name"], name);
                const AlignedBox region{f["min"].vector(3), f["max"].vector(3)};
                if (!(region.min.array() < region.max.array()).all())
                    f.fail("min must be below max along every axis");
                scene_.gates.push_back({name, region});
            }

            Eigen::Vector3d parsePoint(const Field &f)
            {
                remember(f);
                Eigen::Vector3d p;
                if (scene_.planar)
                    p << f.vector(2), scene_.planeHeight;
                else
                    p = f.vector(3);
                if (!scene_.bounds.contains(p))
                    f.fail("outside the scene bounds");
                return p;
            }

            void parseClasses(const Field &f)
            {
                for (const auto &item : f.items())
                {
                    std::istringstream words(item.string());
                    std::string gate;
                    while (words >> gate)
                        if (std::none_of(scene_.gates.begin(), scene_.gates.end(),
                                         [&](const Gate &g) { return g.name == gate; }))
                            item.fail("no gate named '" + gate + "'");
                    scene_.classes.push_back(item.string());
                }
            }

            void parseQuery(const Field &f)
            {
                f.expectMap({"name", "start", "goal", "settings"});
                Query q;
                q.name = f["name"].string();
                for (const auto &other : scene_.queries)
                    if (other.name == q.name)
                        f["name"].fail("a query named '" + q.name + "' already exists");
                q.start = parsePoint(f["start"]);
                q.goal = parsePoint(f["goal"]);
                q.settings = defaults_;
                if (f.has("settings"))
                    applySettings(f["settings"], q.settings);
                scene_.queries.push_back(std::move(q));
            }

            const std::string &file_;
            std::string baseDir_;
            Scene scene_;
            NamedSettings defaults_;
        };
    } // namespace

    Scene parseScene(const std::string &text, const std::string &file, const std::string &baseDir)
    {
        YAML::Node root;
        try
        {
            root = YAML::Load(text);
        }
        catch (const YAML::ParserException &e)
        {
            throw SceneError(file, e.mark.line + 1, "", "malformed YAML: " + e.msg);
        }
        try
        {
            return Parser(file, baseDir).parse(root);
        }
        catch (const YAML::Exception &e)
        {
            throw SceneError(file, e.mark.line + 1, "", e.msg);
        }
    }

    Scene loadScene(const std::string &path)
    {
        std::error_code error;
        if (!std::filesystem::is_regular_file(path, error))
            throw SceneError(path, 0, "", "no such scene file");
        std::ifstream in(path);
        if (!in)
            throw SceneError(path, 0, "", "cannot read the scene file");
        std::ostringstream text;
        text << in.rdbuf();
        if (in.bad())
            throw SceneError(path, 0, "", "cannot read the scene file");
        const auto base = std::filesystem::path(path).parent_path().string();
        return parseScene(text.str(), path, base.empty() ? "." : base);
    }
} // namespace ctopprm::scene
