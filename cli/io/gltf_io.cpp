// gltf_io.cpp - glTF through tinygltf behind gltf_io.h's C interface.
// The project's one C++ translation unit (the Makefile links -ltinygltf).
#include <tiny_gltf.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

extern "C" {
#include <sys/stat.h>
#include <cjson/cJSON.h>
#include "io/gltf_io.h"
#include "nrm/mat4.h"
#include "nrm/mesh_normals.h"
#include "nrm/normalize.h"
}

namespace {

struct failure {
    nrm_status status;
    std::string message;
};

[[noreturn]] void fail(const std::string &msg, nrm_status st = NRM_E_ARG) { throw failure{st, msg}; }

// Images are not used: skip decoding them.
bool skip_image(tinygltf::Image *, const int, std::string *, std::string *, int, int, const unsigned char *, int,
                void *)
{
    return true;
}

// The files a glTF names (external buffers), read by our callbacks instead of
// tinygltf's: regular files only (its own reader took a directory's size as
// 2^63 - 1 and failed as "out of memory"), at most 2 GiB, the path as given
// (no ~ or variable expansion), nothing written.
const size_t max_external_file = (size_t)1 << 31;

bool regular_file(const std::string &path, struct stat *st) { return ::stat(path.c_str(), st) == 0 && S_ISREG(st->st_mode); }

bool external_exists(const std::string &path, void *)
{
    struct stat st;
    return regular_file(path, &st);
}

std::string external_path(const std::string &path, void *) { return path; }

bool external_read(std::vector<unsigned char> *out, std::string *err, const std::string &path, void *)
{
    struct stat st;
    if (!regular_file(path, &st) || (size_t)st.st_size > max_external_file) {
        if (err) *err += "'" + path + "' is not a regular file of at most 2 GiB";
        return false;
    }
    FILE *f = std::fopen(path.c_str(), "rb");
    if (!f) {
        if (err) *err += "cannot open '" + path + "': " + std::strerror(errno);
        return false;
    }
    out->resize((size_t)st.st_size);
    size_t got = out->empty() ? 0 : std::fread(out->data(), 1, out->size(), f);
    std::fclose(f);
    if (got != out->size()) {
        if (err) *err += "cannot read '" + path + "'";
        return false;
    }
    return true;
}

bool external_write(std::string *err, const std::string &, const std::vector<unsigned char> &, void *)
{
    if (err) *err += "the loader writes nothing";
    return false;
}

// count elements of elem bytes, stride apart, from byte offset of view vi:
// every byte read inside the view and the view inside its buffer.
const unsigned char *view_data(const tinygltf::Model &m, int vi, size_t offset, size_t elem, size_t stride, size_t count,
                               size_t align, const std::string &name)
{
    if (vi < 0 || (size_t)vi >= m.bufferViews.size())
        fail(name + " has no valid buffer view");
    const tinygltf::BufferView &bv = m.bufferViews[vi];
    if (bv.buffer < 0 || (size_t)bv.buffer >= m.buffers.size())
        fail(name + " refers to a missing buffer");
    const tinygltf::Buffer &b = m.buffers[bv.buffer];
    size_t st = stride ? stride : bv.byteStride ? bv.byteStride : elem;
    if (st < elem)
        fail(name + " has a stride smaller than its element");
    if ((bv.byteOffset + offset) % align || st % align)
        fail(name + " is not aligned to its " + std::to_string(align) + "-byte components (glTF 2.0, 3.6.2.4)");
    if (bv.byteOffset > b.data.size() || bv.byteLength > b.data.size() - bv.byteOffset)
        fail("buffer view " + std::to_string(vi) + " runs past its buffer");
    if (offset > bv.byteLength || bv.byteLength - offset < elem || (count - 1) > (bv.byteLength - offset - elem) / st)
        fail(name + " runs past its buffer view");
    return b.data.data() + bv.byteOffset + offset;
}

const unsigned char *accessor_data(const tinygltf::Model &m, int index, int type, const std::vector<int> &components,
                                   size_t *count, size_t *stride, int *component)
{
    if (index < 0 || (size_t)index >= m.accessors.size())
        fail("accessor " + std::to_string(index) + " does not exist");
    const tinygltf::Accessor &a = m.accessors[index];
    std::string name = "accessor " + std::to_string(index);
    if (a.type != type)
        fail(name + " has the wrong type for its attribute");
    bool ok = false;
    for (int c : components) ok = ok || a.componentType == c;
    if (!ok)
        fail(name + " has the wrong component type for its attribute");
    if (a.count == 0 || a.count > NRM_SCENE_MAX_VERTICES * 3)
        fail(name + " has " + std::to_string(a.count) + " elements", a.count ? NRM_E_RANGE : NRM_E_ARG);
    size_t comp = (size_t)tinygltf::GetComponentSizeInBytes(a.componentType);
    size_t elem = comp * (size_t)tinygltf::GetNumComponentsInType(type);
    *count = a.count;
    *component = a.componentType;
    if (a.bufferView < 0 && a.sparse.isSparse) { /* all zeros but what the sparse part sets */
        *stride = 0;
        return nullptr;
    }
    const unsigned char *p = view_data(m, a.bufferView, a.byteOffset, elem, 0, a.count, comp, name);
    const tinygltf::BufferView &bv = m.bufferViews[a.bufferView];
    *stride = bv.byteStride ? bv.byteStride : elem;
    return p;
}

// One component as float: glTF's normalized integers (3.11) or the integer itself.
float component(const unsigned char *e, int type, bool normalized)
{
    switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: { int8_t v; std::memcpy(&v, e, 1); return normalized ? std::fmax(v / 127.0f, -1.0f) : v; }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? e[0] / 255.0f : e[0];
    case TINYGLTF_COMPONENT_TYPE_SHORT: { int16_t v; std::memcpy(&v, e, 2); return normalized ? std::fmax(v / 32767.0f, -1.0f) : v; }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { uint16_t v; std::memcpy(&v, e, 2); return normalized ? v / 65535.0f : v; }
    default: { float v; std::memcpy(&v, e, 4); return v; }
    }
}

uint32_t index_value(const unsigned char *e, int comp)
{
    if (comp == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) return e[0];
    if (comp == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) { uint16_t s; std::memcpy(&s, e, 2); return s; }
    uint32_t v;
    std::memcpy(&v, e, 4);
    return v;
}

// A sparse accessor's substitutions (glTF 2.0, 3.6.2.3) over out (3 floats an element).
void apply_sparse(const tinygltf::Model &m, const tinygltf::Accessor &a, const std::string &name, std::vector<float> &out)
{
    const auto &sp = a.sparse;
    size_t n = (size_t)sp.count, comp = (size_t)tinygltf::GetComponentSizeInBytes(a.componentType);
    int ic = sp.indices.componentType;
    if (sp.count < 1 || sp.count > (int)a.count ||
        (ic != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ic != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
         ic != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
        fail(name + " has a malformed sparse part");
    size_t isz = (size_t)tinygltf::GetComponentSizeInBytes(ic);
    const unsigned char *ix = view_data(m, sp.indices.bufferView, (size_t)sp.indices.byteOffset, isz, isz, n, isz,
                                        name + "'s sparse indices");
    const unsigned char *vals = view_data(m, sp.values.bufferView, (size_t)sp.values.byteOffset, 3 * comp, 3 * comp, n, comp,
                                          name + "'s sparse values");
    for (size_t i = 0; i < n; i++) {
        uint32_t k = index_value(ix + i * isz, ic);
        if (k >= a.count)
            fail(name + "'s sparse index " + std::to_string(i) + " is " + std::to_string(k) + ", past its elements");
        for (int c = 0; c < 3; c++)
            out[3 * k + c] = component(vals + i * 3 * comp + c * comp, a.componentType, a.normalized);
    }
}

// A VEC3 attribute as floats: float, or integers (KHR_mesh_quantization), with a sparse part applied.
std::vector<float> read_vec3(const tinygltf::Model &m, int index, const char *what)
{
    size_t count, stride;
    int comp;
    const unsigned char *p = accessor_data(m, index, TINYGLTF_TYPE_VEC3,
                                           {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE,
                                            TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_SHORT,
                                            TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
                                           &count, &stride, &comp);
    const tinygltf::Accessor &a = m.accessors[index];
    size_t cs = (size_t)tinygltf::GetComponentSizeInBytes(comp);
    std::vector<float> out(3 * count, 0.0f);
    for (size_t i = 0; p && i < count; i++)
        for (int k = 0; k < 3; k++)
            out[3 * i + k] = component(p + i * stride + k * cs, comp, a.normalized);
    if (a.sparse.isSparse)
        apply_sparse(m, a, "accessor " + std::to_string(index), out);
    for (size_t i = 0; i < 3 * count; i++)
        if (!std::isfinite(out[i]))
            fail(std::string(what) + " " + std::to_string(i / 3) + " of accessor " + std::to_string(index) + " is not finite");
    return out;
}

std::vector<uint32_t> read_indices(const tinygltf::Model &m, int index, size_t vertex_count)
{
    size_t count, stride;
    int comp;
    const unsigned char *p = accessor_data(m, index, TINYGLTF_TYPE_SCALAR,
                                           {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                            TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
                                           &count, &stride, &comp);
    if (!p || m.accessors[index].sparse.isSparse || m.accessors[index].normalized)
        fail("accessor " + std::to_string(index) + " holds indices: they may be neither sparse nor normalized");
    std::vector<uint32_t> out(count);
    for (size_t i = 0; i < count; i++) {
        uint32_t v = index_value(p + i * stride, comp);
        if (v >= vertex_count)
            fail("index " + std::to_string(i) + " of accessor " + std::to_string(index) + " is " + std::to_string(v) +
                 ", past the " + std::to_string(vertex_count) + " vertices");
        out[i] = v;
    }
    return out;
}

// A strip's or a fan's vertices as a triangle list (glTF 2.0, 3.7.2.1): strip
// triangle i is (i, i + 1 + i % 2, i + 2 - i % 2), fan triangle i (0, i + 1, i + 2).
std::vector<uint32_t> triangle_list(const std::vector<uint32_t> &v, int mode, const std::string &mesh)
{
    if (v.size() < 3)
        fail("a triangle " + std::string(mode == TINYGLTF_MODE_TRIANGLE_STRIP ? "strip" : "fan") + " of mesh '" + mesh +
             "' has " + std::to_string(v.size()) + " vertices, fewer than 3");
    std::vector<uint32_t> out;
    out.reserve(3 * (v.size() - 2));
    for (size_t i = 0; i + 2 < v.size(); i++) {
        size_t a = mode == TINYGLTF_MODE_TRIANGLE_STRIP ? i : 0;
        size_t b = mode == TINYGLTF_MODE_TRIANGLE_STRIP ? i + 1 + i % 2 : i + 1;
        size_t c = mode == TINYGLTF_MODE_TRIANGLE_STRIP ? i + 2 - i % 2 : i + 2;
        out.push_back(v[a]); out.push_back(v[b]); out.push_back(v[c]);
    }
    return out;
}

nrm_material map_material(const tinygltf::Model &m, int index)
{
    nrm_material out = {{0.04f, 0.04f, 0.04f}, {0.8f, 0.8f, 0.8f}, {0.2f, 0.2f, 0.2f}, 32.0f, 1}; /* glTF's default material: single-sided */
    if (index < 0)
        return out;
    if ((size_t)index >= m.materials.size())
        fail("material " + std::to_string(index) + " does not exist");
    const tinygltf::Material &mat = m.materials[index];
    out.single_sided = !mat.doubleSided;
    if (mat.extras.Has("phong")) {
        const tinygltf::Value &ph = mat.extras.Get("phong");
        auto rgb = [&](const char *key, float *dst) {
            const tinygltf::Value &v = ph.Get(key);
            if (!v.IsArray() || v.ArrayLen() != 3) fail(std::string("material extras.phong.") + key + " is not an RGB triple");
            for (int k = 0; k < 3; k++) {
                if (!v.Get(k).IsNumber()) fail(std::string("material extras.phong.") + key + " is not numeric");
                dst[k] = (float)v.Get(k).GetNumberAsDouble();
            }
        };
        rgb("ambient", out.ambient);
        rgb("diffuse", out.diffuse);
        rgb("specular", out.specular);
        const tinygltf::Value &sh = ph.Get("shininess");
        if (!sh.IsNumber()) fail("material extras.phong.shininess is not a number");
        out.shininess = (float)sh.GetNumberAsDouble();
        return out;
    }
    const tinygltf::PbrMetallicRoughness &p = mat.pbrMetallicRoughness;
    double metal = p.metallicFactor, rough = p.roughnessFactor;
    for (int k = 0; k < 3; k++) {
        double base = p.baseColorFactor.size() == 4 ? p.baseColorFactor[k] : 1.0;
        out.diffuse[k] = (float)(base * (1 - metal));
        out.specular[k] = (float)(0.04 * (1 - metal) + base * metal);
        out.ambient[k] = (float)(0.05 * base);
    }
    double alpha = rough * rough;
    out.shininess = alpha > 0 ? (float)std::fmin(1024.0, std::fmax(1.0, 2.0 / (alpha * alpha) - 2.0)) : 1024.0f;
    return out;
}

void local_matrix(const tinygltf::Node &n, float out[16])
{
    if (n.matrix.size() == 16) {
        for (int i = 0; i < 16; i++) out[i] = (float)n.matrix[i];
        return;
    }
    float t[3] = {0, 0, 0}, q[4] = {0, 0, 0, 1}, s[3] = {1, 1, 1};
    for (size_t i = 0; i < 3 && n.translation.size() == 3; i++) t[i] = (float)n.translation[i];
    for (size_t i = 0; i < 4 && n.rotation.size() == 4; i++) q[i] = (float)n.rotation[i];
    for (size_t i = 0; i < 3 && n.scale.size() == 3; i++) s[i] = (float)n.scale[i];
    nrm_mat4_trs(out, t, q, s);
}

struct loader {
    const tinygltf::Model &m;
    nrm_scene *s;
    gltf_report *rep;
    std::vector<char> on_path;
    std::vector<nrm_light> point_lights; // attenuated once the bounds are known

    void mesh(const tinygltf::Mesh &mesh, const float world[16])
    {
        for (const tinygltf::Primitive &p : mesh.primitives) {
            if (p.mode != -1 && p.mode != TINYGLTF_MODE_TRIANGLES && p.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
                p.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
                rep->primitives_skipped++; /* points and lines */
                continue;
            }
            auto pos_it = p.attributes.find("POSITION");
            if (pos_it == p.attributes.end())
                fail("a primitive of mesh '" + mesh.name + "' has no POSITION");
            std::vector<float> pos = read_vec3(m, pos_it->second, "position");
            size_t vc = pos.size() / 3;
            std::vector<uint32_t> idx;
            if (p.indices >= 0)
                idx = read_indices(m, p.indices, vc);
            else
                for (size_t i = 0; i < vc; i++) idx.push_back((uint32_t)i);
            if (p.mode == TINYGLTF_MODE_TRIANGLE_STRIP || p.mode == TINYGLTF_MODE_TRIANGLE_FAN)
                idx = triangle_list(idx, p.mode, mesh.name);
            if (idx.size() % 3 != 0 || idx.empty())
                fail("a triangle primitive of mesh '" + mesh.name + "' has " + std::to_string(idx.size()) +
                     " indices, not a multiple of 3");
            std::vector<float> nrm;
            auto n_it = p.attributes.find("NORMAL");
            if (n_it != p.attributes.end()) {
                nrm = read_vec3(m, n_it->second, "normal");
                if (nrm.size() != pos.size())
                    fail("mesh '" + mesh.name + "' has " + std::to_string(nrm.size() / 3) + " normals for " +
                         std::to_string(vc) + " positions");
            }
            nrm_material mat = map_material(m, p.material);
            if (nrm_scene_add_material(s, &mat) != NRM_OK)
                fail("out of memory", NRM_E_NOMEM);
            nrm_status st = nrm_scene_add_mesh(s, pos.data(), nrm.empty() ? nullptr : nrm.data(), vc, idx.data(),
                                               idx.size() / 3, world, (uint32_t)(s->material_count - 1));
            if (st != NRM_OK)
                fail("mesh '" + mesh.name + "' was rejected: " + nrm_strerror(st), st);
            nrm_mesh *added = &s->meshes[s->mesh_count - 1];
            if (nrm.empty()) {
                rep->normals_generated++;
                if (nrm_mesh_flat_normals(added) != NRM_OK)
                    fail("out of memory", NRM_E_NOMEM);
            } else {
                for (size_t i = 0; i < vc; i++) { // the file's normals, made unit
                    nrm_vec3 v = nrm_normalize_robust(nrm_v3(added->normals[3 * i], added->normals[3 * i + 1], added->normals[3 * i + 2]));
                    added->normals[3 * i] = v.x; added->normals[3 * i + 1] = v.y; added->normals[3 * i + 2] = v.z;
                }
            }
        }
    }

    void node(int index, const float parent[16], int depth)
    {
        if (index < 0 || (size_t)index >= m.nodes.size())
            fail("node " + std::to_string(index) + " does not exist");
        if (on_path[index])
            fail("node " + std::to_string(index) + " is its own ancestor (a cycle)");
        if (depth > 64)
            fail("the node tree is deeper than 64", NRM_E_RANGE);
        on_path[index] = 1;
        const tinygltf::Node &n = m.nodes[index];
        float local[16], world[16];
        local_matrix(n, local);
        nrm_mat4_mul(world, parent, local);
        if (n.mesh >= 0) {
            if ((size_t)n.mesh >= m.meshes.size())
                fail("node " + std::to_string(index) + " refers to a missing mesh");
            mesh(m.meshes[n.mesh], world);
        }
        if (n.camera >= 0 && !s->has_camera) {
            if ((size_t)n.camera >= m.cameras.size())
                fail("node " + std::to_string(index) + " refers to a missing camera");
            const tinygltf::Camera &c = m.cameras[n.camera];
            if (c.type == "perspective" && !(c.perspective.yfov > 0 && c.perspective.yfov < 3.14159))
                fail("camera " + std::to_string(n.camera) + " has yfov " + std::to_string(c.perspective.yfov) +
                     " rad; a perspective camera needs 0 < yfov < pi");
            if (c.type == "perspective" && c.perspective.yfov > 0 && c.perspective.znear > 0 &&
                nrm_mat4_invert(s->camera.view, world)) {
                s->camera.yfov = (float)c.perspective.yfov;
                s->camera.znear = (float)c.perspective.znear;
                s->camera.zfar = (float)c.perspective.zfar; // 0: infinite, set from the bounds later
                s->has_camera = 1;
                rep->camera_from_file = 1;
            }
        }
        auto ext = n.extensions.find("KHR_lights_punctual");
        if (ext != n.extensions.end() && ext->second.Has("light")) {
            /* as a double first: GetNumberAsInt() of a real beyond int's range is undefined */
            const tinygltf::Value &lv = ext->second.Get("light");
            double ld = lv.IsNumber() ? lv.GetNumberAsDouble() : -1;
            if (!(ld >= 0 && ld < (double)m.lights.size()) || ld != (double)(size_t)ld)
                fail("node " + std::to_string(index) + " refers to a missing light");
            size_t li = (size_t)ld;
            const tinygltf::Light &L = m.lights[li];
            nrm_light l;
            l.type = L.type == "directional" ? NRM_LIGHT_DIRECTIONAL : NRM_LIGHT_POINT;
            for (int k = 0; k < 3; k++)
                l.color[k] = (float)((L.color.size() == 3 ? L.color[k] : 1.0) * L.intensity);
            l.position = nrm_mat4_point(world, nrm_v3(0, 0, 0));
            l.direction = nrm_normalize_robust(nrm_mat4_dir(world, nrm_v3(0, 0, -1)));
            if (l.type == NRM_LIGHT_POINT) point_lights.push_back(l);
            else if (nrm_scene_add_light(s, &l) != NRM_OK) fail("out of memory", NRM_E_NOMEM);
            rep->lights_from_file++;
        }
        for (int child : n.children)
            node(child, world, depth + 1);
        on_path[index] = 0;
    }
};

// Input control over recursion: tinygltf's JSON parser recurses, so the
// nesting is checked first, iteratively, outside strings.
const int max_json_depth = 64;

void check_nesting(const unsigned char *p, size_t n)
{
    int depth = 0, in_string = 0;
    for (size_t i = 0; i < n; i++) {
        unsigned char c = p[i];
        if (in_string) {
            if (c == '\\') i++;
            else if (c == '"') in_string = 0;
        } else if (c == '"') {
            in_string = 1;
        } else if (c == '{' || c == '[') {
            if (++depth > max_json_depth)
                fail("its JSON nests deeper than " + std::to_string(max_json_depth) + " (at byte " + std::to_string(i) + ")",
                     NRM_E_RANGE);
        } else if (c == '}' || c == ']') {
            depth--;
        }
    }
}

// A message for one line of a terminal: the file's bytes outside printable
// ASCII become '?'.
std::string printable(const std::string &s)
{
    std::string out = s;
    for (char &c : out)
        if ((unsigned char)c < 0x20 || (unsigned char)c >= 0x7f) c = '?';
    return out;
}

uint32_t le32(const unsigned char *p) { return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24; }

// Strict where the spec is (glTF 2.0, 3.6.2 and 5.x): fields that tinygltf
// reads leniently, checked in the JSON itself (cJSON, after the nesting scan).
void check_fields(const char *json, size_t n)
{
    cJSON *root = cJSON_ParseWithLength(json, n);
    if (!root)
        return; // tinygltf reports what is wrong with it
    const char *arrays[3] = {"bufferViews", "accessors", "nodes"};
    std::string bad;
    for (int k = 0; k < 3 && bad.empty(); k++) {
        const cJSON *arr = cJSON_GetObjectItemCaseSensitive(root, arrays[k]);
        int i = 0;
        for (const cJSON *o = cJSON_IsArray(arr) ? arr->child : nullptr; o && bad.empty(); o = o->next, i++) {
            for (const char *f : {"byteOffset", "byteStride", "byteLength", "count"}) {
                const cJSON *v = cJSON_GetObjectItemCaseSensitive(o, f);
                if (v && (!cJSON_IsNumber(v) || v->valuedouble < 0 || v->valuedouble != std::floor(v->valuedouble)))
                    bad = std::string(arrays[k]) + "[" + std::to_string(i) + "]." + f + " is not a whole number >= 0";
            }
            const cJSON *mx = cJSON_GetObjectItemCaseSensitive(o, "matrix");
            if (bad.empty() && mx && (!cJSON_IsArray(mx) || cJSON_GetArraySize(mx) != 16))
                bad = std::string(arrays[k]) + "[" + std::to_string(i) + "].matrix has " +
                      std::to_string(cJSON_IsArray(mx) ? cJSON_GetArraySize(mx) : 0) + " elements, not 16";
        }
    }
    cJSON_Delete(root);
    if (!bad.empty())
        fail(bad);
}

// The JSON of a .gltf (all of it) or of a GLB (its first chunk, after a
// version-2 header).
void check_json(const std::vector<unsigned char> &f, bool binary)
{
    const unsigned char *j = f.data();
    size_t n = f.size();
    if (binary) {
        if (f.size() < 20)
            return; // tinygltf refuses it
        if (le32(&f[4]) != 2)
            fail("its GLB header says version " + std::to_string(le32(&f[4])) + "; glTF 2.0 is version 2");
        j = f.data() + 20;
        n = std::min<size_t>(le32(&f[12]), f.size() - 20);
    }
    check_nesting(j, n);
    check_fields((const char *)j, n);
}

// Budgets on what the node graph expands to, counted before anything is
// expanded: a node may list the same child many times, so a small DAG can
// stand for exponentially many instances.  Node instances count too: the
// loader visits every one, meshes or not.
const double max_instances = 65536, max_triangles = 16777216, max_node_instances = 1048576;

struct graph_count {
    const tinygltf::Model &m;
    std::vector<double> inst, tris, nodes;
    std::vector<char> state; // 0 unseen, 1 on the path, 2 done

    double mesh_triangles(int mi) const
    {
        double t = 0;
        if (mi < 0 || (size_t)mi >= m.meshes.size())
            return 0;
        for (const tinygltf::Primitive &p : m.meshes[mi].primitives) {
            auto pos = p.attributes.find("POSITION");
            int a = p.indices >= 0 ? p.indices : pos != p.attributes.end() ? pos->second : -1;
            if (a < 0 || (size_t)a >= m.accessors.size())
                continue;
            double n = (double)m.accessors[a].count;
            if (p.mode == -1 || p.mode == TINYGLTF_MODE_TRIANGLES) t += n / 3;
            else if (p.mode == TINYGLTF_MODE_TRIANGLE_STRIP || p.mode == TINYGLTF_MODE_TRIANGLE_FAN) t += std::fmax(0, n - 2);
        }
        return t;
    }

    void visit(int n, int depth)
    {
        if (n < 0 || (size_t)n >= m.nodes.size() || state[n] == 2)
            return; // a missing node is the loader's to report
        if (state[n] == 1)
            fail("node " + std::to_string(n) + " is its own ancestor (a cycle)");
        if (depth > 64)
            fail("the node tree is deeper than 64", NRM_E_RANGE);
        state[n] = 1;
        const tinygltf::Node &nd = m.nodes[n];
        inst[n] = nd.mesh >= 0 ? 1 : 0;
        tris[n] = mesh_triangles(nd.mesh);
        nodes[n] = 1;
        for (int c : nd.children) {
            visit(c, depth + 1);
            if (c >= 0 && (size_t)c < m.nodes.size()) { inst[n] += inst[c]; tris[n] += tris[c]; nodes[n] += nodes[c]; }
        }
        state[n] = 2;
    }
};

void check_budgets(const tinygltf::Model &m, const std::vector<int> &roots)
{
    std::vector<double> zero(m.nodes.size(), 0);
    graph_count g{m, zero, zero, zero, std::vector<char>(m.nodes.size(), 0)};
    double inst = 0, tris = 0, nodes = 0;
    for (int r : roots) {
        g.visit(r, 0);
        if (r >= 0 && (size_t)r < m.nodes.size()) { inst += g.inst[r]; tris += g.tris[r]; nodes += g.nodes[r]; }
    }
    char msg[256];
    if (nodes > max_node_instances || inst > max_instances || tris > max_triangles) {
        std::snprintf(msg, sizeof msg,
                      "its node graph makes %.0f node instances, %.0f mesh instances and %.0f triangles (at most %.0f, %.0f and %.0f)",
                      nodes, inst, tris, max_node_instances, max_instances, max_triangles);
        fail(msg, NRM_E_RANGE);
    }
}

std::vector<unsigned char> read_file(const char *path)
{
    FILE *f = std::fopen(path, "rb");
    if (!f)
        fail(std::string("cannot open: ") + std::strerror(errno));
    std::vector<unsigned char> bytes;
    unsigned char buf[65536];
    size_t got;
    while ((got = std::fread(buf, 1, sizeof buf, f)) > 0) {
        if (bytes.size() + got > ((size_t)1 << 31)) {
            std::fclose(f);
            fail("larger than 2 GiB", NRM_E_RANGE);
        }
        bytes.insert(bytes.end(), buf, buf + got);
    }
    std::fclose(f);
    return bytes;
}

} // namespace

extern "C" nrm_status gltf_load(const char *path, nrm_scene **out, gltf_report *report, char *err, size_t errlen)
{
    *out = nullptr;
    *report = gltf_report{};
    nrm_scene *s = nrm_scene_create();
    if (!s) {
        std::snprintf(err, errlen, "out of memory");
        return NRM_E_NOMEM;
    }
    try {
        tinygltf::TinyGLTF io;
        io.SetImageLoader(skip_image, nullptr);
        io.SetFsCallbacks(tinygltf::FsCallbacks{external_exists, external_path, external_read, external_write, nullptr});
        tinygltf::Model m;
        std::string e, w;
        std::vector<unsigned char> bytes = read_file(path);
        bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
        check_json(bytes, binary);
        std::string dir = path;
        size_t slash = dir.find_last_of('/');
        dir = slash == std::string::npos ? "." : dir.substr(0, slash);
        bool ok = binary ? io.LoadBinaryFromMemory(&m, &e, &w, bytes.data(), (unsigned)bytes.size(), dir)
                         : io.LoadASCIIFromString(&m, &e, &w, (const char *)bytes.data(), (unsigned)bytes.size(), dir);
        if (!ok) {
            for (char &c : e) if (c == '\n') c = ' ';
            size_t tag = e.find("[json.exception."); /* the JSON library's exception name: not for the user */
            if (tag != std::string::npos && e.find("] ", tag) != std::string::npos)
                e = e.substr(0, tag) + e.substr(e.find("] ", tag) + 2);
            fail("not a valid glTF file: " + (e.empty() ? std::string("parse error") : e));
        }
        for (const std::string &x : m.extensionsRequired)
            if (x == "KHR_draco_mesh_compression")
                fail("its meshes are Draco-compressed (KHR_draco_mesh_compression), which shellrender does not decode: "
                     "export it uncompressed (for example gltf-transform's 'cp' command) and try again");
        loader L{m, s, report, std::vector<char>(m.nodes.size(), 0), {}};
        float id[16];
        nrm_mat4_identity(id);
        std::vector<int> roots;
        if (!m.scenes.empty()) {
            int si = m.defaultScene >= 0 && (size_t)m.defaultScene < m.scenes.size() ? m.defaultScene : 0;
            roots = m.scenes[si].nodes;
        } else { // no scene: every root node
            std::vector<char> child(m.nodes.size(), 0);
            for (const auto &n : m.nodes)
                for (int c : n.children) if (c >= 0 && (size_t)c < child.size()) child[c] = 1;
            for (size_t i = 0; i < m.nodes.size(); i++) if (!child[i]) roots.push_back((int)i);
        }
        check_budgets(m, roots);
        for (int n : roots) L.node(n, id, 0);
        if (s->mesh_count == 0)
            fail("the file has no triangles to draw");
        nrm_vec3 lo, hi;
        nrm_scene_bounds(s, &lo, &hi);
        nrm_vec3 c = nrm_v3_scale(nrm_v3_add(lo, hi), 0.5f);
        for (nrm_light l : L.point_lights) {
            nrm_vec3 d = nrm_v3_sub(c, l.position);
            float d2 = std::fmax(nrm_v3_dot(d, d), 1e-6f);
            for (int k = 0; k < 3; k++) l.color[k] /= d2;
            if (nrm_scene_add_light(s, &l) != NRM_OK) fail("out of memory", NRM_E_NOMEM);
        }
        if (s->has_camera && !(s->camera.zfar > s->camera.znear)) { // infinite: bound the scene
            nrm_vec3 ext = nrm_v3_sub(hi, lo);
            nrm_vec3 eye = nrm_v3(0, 0, 0);
            float inv[16];
            if (nrm_mat4_invert(inv, s->camera.view)) eye = nrm_mat4_point(inv, eye);
            nrm_vec3 de = nrm_v3_sub(c, eye);
            s->camera.zfar = std::sqrt(nrm_v3_dot(de, de)) + std::sqrt(nrm_v3_dot(ext, ext));
        }
    } catch (const failure &f) {
        std::snprintf(err, errlen, "%s", printable(f.message).c_str());
        nrm_scene_destroy(s);
        return f.status;
    } catch (const std::bad_alloc &) {
        std::snprintf(err, errlen, "out of memory");
        nrm_scene_destroy(s);
        return NRM_E_NOMEM;
    } catch (const std::exception &) { /* tinygltf's own index checks: never its text */
        std::snprintf(err, errlen, "not a valid glTF file: an index or size in it does not match its data");
        nrm_scene_destroy(s);
        return NRM_E_ARG;
    }
    *out = s;
    return NRM_OK;
}

namespace {

// Append raw bytes to the buffer and add a view over them.
int add_view(tinygltf::Model &m, const void *data, size_t bytes, int target)
{
    std::vector<unsigned char> &b = m.buffers[0].data;
    while (b.size() % 4) b.push_back(0);
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = b.size();
    v.byteLength = bytes;
    v.target = target;
    const unsigned char *p = static_cast<const unsigned char *>(data);
    b.insert(b.end(), p, p + bytes);
    m.bufferViews.push_back(v);
    return (int)m.bufferViews.size() - 1;
}

int add_accessor(tinygltf::Model &m, int view, int comp, int type, size_t count)
{
    tinygltf::Accessor a;
    a.bufferView = view;
    a.componentType = comp;
    a.type = type;
    a.count = count;
    m.accessors.push_back(a);
    return (int)m.accessors.size() - 1;
}

tinygltf::Value rgb_value(const float *c)
{
    return tinygltf::Value(tinygltf::Value::Array{tinygltf::Value((double)c[0]), tinygltf::Value((double)c[1]),
                                                  tinygltf::Value((double)c[2])});
}

std::vector<double> matrix_of(const float m[16])
{
    return std::vector<double>(m, m + 16);
}

} // namespace

static void save_materials(tinygltf::Model &m, const nrm_scene *s)
{
    for (size_t i = 0; i < s->material_count; i++) {
        const nrm_material &mt = s->materials[i];
        tinygltf::Material out;
        out.pbrMetallicRoughness.baseColorFactor = {mt.diffuse[0], mt.diffuse[1], mt.diffuse[2], 1.0};
        out.pbrMetallicRoughness.metallicFactor = 0.0;
        out.doubleSided = !mt.single_sided;
        double alpha = std::sqrt(2.0 / (mt.shininess + 2.0)); // inverse of the loader's mapping
        out.pbrMetallicRoughness.roughnessFactor = std::sqrt(alpha);
        tinygltf::Value::Object ph;
        ph["ambient"] = rgb_value(mt.ambient);
        ph["diffuse"] = rgb_value(mt.diffuse);
        ph["specular"] = rgb_value(mt.specular);
        ph["shininess"] = tinygltf::Value((double)mt.shininess);
        tinygltf::Value::Object ex;
        ex["phong"] = tinygltf::Value(ph);
        out.extras = tinygltf::Value(ex);
        m.materials.push_back(out);
    }
}

// A node of scene 0.
static void add_scene_node(tinygltf::Model &m, const tinygltf::Node &n)
{
    m.nodes.push_back(n);
    m.scenes[0].nodes.push_back((int)m.nodes.size() - 1);
}

static void save_meshes(tinygltf::Model &m, const nrm_scene *s)
{
    for (size_t i = 0; i < s->mesh_count; i++) {
        const nrm_mesh &me = s->meshes[i];
        tinygltf::Primitive p;
        p.mode = TINYGLTF_MODE_TRIANGLES;
        p.material = (int)me.material;
        int pv = add_view(m, me.positions, 12 * me.vertex_count, TINYGLTF_TARGET_ARRAY_BUFFER);
        int pa = add_accessor(m, pv, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, me.vertex_count);
        std::vector<double> lo(3, INFINITY), hi(3, -INFINITY);
        for (size_t v = 0; v < me.vertex_count; v++)
            for (int k = 0; k < 3; k++) {
                lo[k] = std::fmin(lo[k], me.positions[3 * v + k]);
                hi[k] = std::fmax(hi[k], me.positions[3 * v + k]);
            }
        m.accessors[pa].minValues = lo;
        m.accessors[pa].maxValues = hi;
        p.attributes["POSITION"] = pa;
        int nv = add_view(m, me.normals, 12 * me.vertex_count, TINYGLTF_TARGET_ARRAY_BUFFER);
        p.attributes["NORMAL"] = add_accessor(m, nv, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, me.vertex_count);
        int iv = add_view(m, me.indices, 12 * me.triangle_count, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
        p.indices = add_accessor(m, iv, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, 3 * me.triangle_count);
        tinygltf::Mesh mesh;
        mesh.primitives.push_back(p);
        m.meshes.push_back(mesh);
        tinygltf::Node n;
        n.mesh = (int)m.meshes.size() - 1;
        n.matrix = matrix_of(me.model);
        add_scene_node(m, n);
    }
}

static void save_camera(tinygltf::Model &m, const nrm_scene *s)
{
    if (!s->has_camera)
        return;
    tinygltf::Camera c;
    c.type = "perspective";
    c.perspective.yfov = s->camera.yfov;
    c.perspective.znear = s->camera.znear;
    c.perspective.zfar = s->camera.zfar;
    m.cameras.push_back(c);
    float world[16];
    nrm_mat4_invert(world, s->camera.view);
    tinygltf::Node n;
    n.camera = 0;
    n.matrix = matrix_of(world);
    add_scene_node(m, n);
}

// KHR_lights_punctual, with the intensities the loader maps back to the scene's colours.
static void save_lights(tinygltf::Model &m, const nrm_scene *s)
{
    nrm_vec3 lo, hi;
    nrm_scene_bounds(s, &lo, &hi);
    nrm_vec3 centre = nrm_v3_scale(nrm_v3_add(lo, hi), 0.5f);
    for (size_t i = 0; i < s->light_count; i++) {
        const nrm_light &l = s->lights[i];
        tinygltf::Light L;
        double peak = std::fmax(l.color[0], std::fmax(l.color[1], l.color[2]));
        L.color = {peak > 0 ? l.color[0] / peak : 1, peak > 0 ? l.color[1] / peak : 1, peak > 0 ? l.color[2] / peak : 1};
        L.type = l.type == NRM_LIGHT_DIRECTIONAL ? "directional" : "point";
        tinygltf::Node n;
        if (l.type == NRM_LIGHT_POINT) {
            nrm_vec3 d = nrm_v3_sub(centre, l.position);
            L.intensity = peak * nrm_v3_dot(d, d); // the loader divides by it again
            n.translation = {l.position.x, l.position.y, l.position.z};
        } else {
            L.intensity = peak;
            // the rotation that takes -z to the light's direction
            nrm_vec3 z = nrm_v3(0, 0, -1), d = l.direction, a = nrm_v3_cross(z, d);
            double c = nrm_v3_dot(z, d), w = 1.0 + c;
            double q[4] = {a.x, a.y, a.z, w};
            if (w < 1e-6) q[0] = 0, q[1] = 1, q[2] = 0, q[3] = 0; // opposite: half a turn about y
            double ql = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
            n.rotation = {q[0] / ql, q[1] / ql, q[2] / ql, q[3] / ql};
        }
        m.lights.push_back(L);
        tinygltf::Value::Object ext;
        ext["light"] = tinygltf::Value((int)i);
        n.extensions["KHR_lights_punctual"] = tinygltf::Value(ext);
        add_scene_node(m, n);
    }
}

extern "C" nrm_status gltf_save(const char *path, const nrm_scene *s, char *err, size_t errlen)
{
    try {
        tinygltf::Model m;
        m.asset.version = "2.0";
        m.asset.generator = "shellrender (libnormal)";
        m.buffers.resize(1);
        m.scenes.resize(1);
        m.defaultScene = 0;
        save_materials(m, s);
        save_meshes(m, s);
        save_camera(m, s);
        save_lights(m, s);
        tinygltf::TinyGLTF io;
        if (!io.WriteGltfSceneToFile(&m, path, true, true, true, false))
            fail("cannot write");
    } catch (const failure &f) {
        std::snprintf(err, errlen, "%s", f.message.c_str());
        return f.status;
    } catch (const std::exception &x) {
        std::snprintf(err, errlen, "%s", x.what());
        return NRM_E_NOMEM;
    }
    return NRM_OK;
}
