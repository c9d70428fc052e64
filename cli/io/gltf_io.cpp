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
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include "io/gltf_check.h"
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

// The files a glTF names, read by our callbacks instead of tinygltf's: only
// the buffer files gltf_check() approved, by the path tinygltf asks for, each
// still the regular file of the size it was (images, and tinygltf's second
// try in the working directory, are not found).
bool external_exists(const std::string &path, void *user)
{
    return gltf_checked_file(static_cast<const gltf_checked *>(user), path.c_str()) != nullptr;
}

std::string external_path(const std::string &path, void *) { return path; }

bool external_read(std::vector<unsigned char> *out, std::string *err, const std::string &path, void *user)
{
    const gltf_buffer_file *f = gltf_checked_file(static_cast<const gltf_checked *>(user), path.c_str());
    int fd = f ? ::open(f->real, O_RDONLY | O_NONBLOCK | O_CLOEXEC) : -1;
    struct stat st;
    if (fd < 0 || ::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || (size_t)st.st_size != f->bytes) {
        if (err) *err += f ? "'" + path + "' changed since it was checked" : "'" + path + "' is not read";
        if (fd >= 0) ::close(fd);
        return false;
    }
    out->resize(f->bytes);
    size_t got = 0;
    while (got < out->size()) {
        ssize_t r = ::read(fd, out->data() + got, out->size() - got);
        if (r <= 0) break;
        got += (size_t)r;
    }
    ::close(fd);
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

// A triangle with a vertex twice has no area, and neither renderer draws it
// (GL makes no fragment of it): dropped, so that it costs no memory.
bool degenerate(uint32_t a, uint32_t b, uint32_t c) { return a == b || b == c || a == c; }

// A strip's or a fan's vertices as a triangle list (glTF 2.0, 3.7.2.1): strip
// triangle i is (i, i + 1 + i % 2, i + 2 - i % 2), fan triangle i (0, i + 1, i + 2).
std::vector<uint32_t> triangle_list(const std::vector<uint32_t> &v, int mode, const std::string &mesh)
{
    if (v.size() < 3)
        fail("a triangle " + std::string(mode == TINYGLTF_MODE_TRIANGLE_STRIP ? "strip" : "fan") + " of mesh '" + mesh +
             "' has " + std::to_string(v.size()) + " vertices, fewer than 3");
    std::vector<uint32_t> out;
    size_t keep = 0;
    for (int pass = 0; pass < 2; pass++) { /* count, then fill: no more memory than the triangles drawn */
        if (pass) out.reserve(3 * keep);
        for (size_t i = 0; i + 2 < v.size(); i++) {
            size_t a = mode == TINYGLTF_MODE_TRIANGLE_STRIP ? i : 0;
            size_t b = mode == TINYGLTF_MODE_TRIANGLE_STRIP ? i + 1 + i % 2 : i + 1;
            size_t c = mode == TINYGLTF_MODE_TRIANGLE_STRIP ? i + 2 - i % 2 : i + 2;
            if (degenerate(v[a], v[b], v[c])) continue;
            if (!pass) { keep++; continue; }
            out.push_back(v[a]); out.push_back(v[b]); out.push_back(v[c]);
        }
    }
    return out;
}

// A triangle list without its degenerate triangles, in place.
void drop_degenerate(std::vector<uint32_t> &idx)
{
    size_t n = 0;
    for (size_t i = 0; i + 2 < idx.size(); i += 3)
        if (!degenerate(idx[i], idx[i + 1], idx[i + 2])) {
            idx[n] = idx[i]; idx[n + 1] = idx[i + 1]; idx[n + 2] = idx[i + 2];
            n += 3;
        }
    idx.resize(n);
    idx.shrink_to_fit();
}

/* Light `index` of the file into the scene, or a failure naming it. */
void add_light(nrm_scene *s, const nrm_light &l, size_t index)
{
    if (nrm_status st = nrm_scene_add_light(s, &l))
        fail(st == NRM_E_NOMEM ? std::string("out of memory")
                               : "light " + std::to_string(index) + " has a colour, intensity, position or direction that is not finite",
             st);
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
        if (!ph.IsObject()) // Get() on anything else is an assertion in tiny_gltf.h
            fail("material extras.phong is not an object");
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
    struct point_light { nrm_light light; size_t index; };
    std::vector<point_light> point_lights; // attenuated once the bounds are known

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
            if (p.mode == TINYGLTF_MODE_TRIANGLE_STRIP || p.mode == TINYGLTF_MODE_TRIANGLE_FAN) {
                idx = triangle_list(idx, p.mode, mesh.name);
            } else {
                if (idx.size() % 3 != 0 || idx.empty())
                    fail("a triangle primitive of mesh '" + mesh.name + "' has " + std::to_string(idx.size()) +
                         " indices, not a multiple of 3");
                drop_degenerate(idx);
            }
            if (idx.empty()) { /* nothing to draw */
                rep->primitives_degenerate++;
                continue;
            }
            std::vector<float> nrm;
            auto n_it = p.attributes.find("NORMAL");
            if (n_it != p.attributes.end()) {
                nrm = read_vec3(m, n_it->second, "normal");
                if (nrm.size() != pos.size())
                    fail("mesh '" + mesh.name + "' has " + std::to_string(nrm.size() / 3) + " normals for " +
                         std::to_string(vc) + " positions");
            }
            nrm_material mat = map_material(m, p.material);
            if (nrm_status ms = nrm_scene_add_material(s, &mat))
                fail(ms == NRM_E_NOMEM ? std::string("out of memory") : "mesh '" + mesh.name + "' has a material with a colour or shininess that is not finite", ms);
            nrm_status st = nrm_scene_add_mesh(s, pos.data(), nrm.empty() ? nullptr : nrm.data(), vc, idx.data(),
                                               idx.size() / 3, world, (uint32_t)(s->material_count - 1));
            if (st == NRM_E_ARG) { // what add_mesh() refused, said: the data in float, or the nodes' transform
                auto finite = [](const float *a, size_t n) {
                    return std::all_of(a, a + n, [](float x) { return std::isfinite(x); });
                };
                if (!finite(pos.data(), pos.size()) || !finite(nrm.data(), nrm.size()))
                    fail("mesh '" + mesh.name + "' has a position or a normal that is not finite");
                if (!finite(world, 16))
                    fail("mesh '" + mesh.name + "' is placed by node transforms past float's range");
            }
            if (st != NRM_OK)
                fail("mesh '" + mesh.name + "' was rejected: " + nrm_strerror(st), st);
            bool flat = nrm.empty();
            std::vector<float>().swap(pos); /* the scene has its copy: freed before flat normals take theirs */
            std::vector<float>().swap(nrm);
            std::vector<uint32_t>().swap(idx);
            nrm_mesh *added = &s->meshes[s->mesh_count - 1];
            if (flat) {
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
            // below 1e-4 rad a 1080-row frame's pixels are finer than float resolves a view a unit
            // away from an eye a few units out (2^-23 of its distance): refused, not drawn as noise
            if (c.type == "perspective" && !(c.perspective.yfov >= 1e-4 && c.perspective.yfov < 3.14159))
            {
                char yfov[32];
                snprintf(yfov, sizeof yfov, "%g", c.perspective.yfov);
                fail("camera " + std::to_string(n.camera) + " has yfov " + yfov +
                     " rad; a perspective camera needs 1e-4 <= yfov < pi");
            }
            // glTF 2.0, 5.13: znear above 0, and zfar, where given (0: none, infinite), greater than znear
            if (c.type == "perspective" &&
                (!(c.perspective.znear > 0) || (c.perspective.zfar > 0 && !(c.perspective.zfar > c.perspective.znear)))) {
                char planes[64];
                snprintf(planes, sizeof planes, "znear %g and zfar %g", c.perspective.znear, c.perspective.zfar);
                fail("camera " + std::to_string(n.camera) + " has " + planes +
                     "; a perspective camera needs 0 < znear < zfar (zfar 0: none, infinite)");
            }
            if (c.type == "perspective" && nrm_mat4_invert(s->camera.view, world)) { // yfov and znear checked above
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
            if (l.type == NRM_LIGHT_POINT) point_lights.push_back({l, li});
            else add_light(s, l, li);
            rep->lights_from_file++;
        }
        for (int child : n.children)
            node(child, world, depth + 1);
        on_path[index] = 0;
    }
};

// A message for one line of a terminal: the file's bytes outside printable
// ASCII become '?'.
std::string printable(const std::string &s)
{
    std::string out = s;
    for (char &c : out)
        if ((unsigned char)c < 0x20 || (unsigned char)c >= 0x7f) c = '?';
    return out;
}

// The model file, its size known before it is read.
std::vector<unsigned char> read_file(const char *path)
{
    int fd = ::open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0)
        fail(std::string("cannot open: ") + std::strerror(errno));
    struct stat st;
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd);
        fail("not a regular file");
    }
    if ((size_t)st.st_size > GLTF_MAX_FILE_BYTES) {
        ::close(fd);
        fail("it has " + std::to_string((long long)st.st_size) + " bytes; the budget is " +
                 std::to_string(GLTF_MAX_FILE_BYTES) + " (docs/input-limits.md)", NRM_E_RANGE);
    }
    std::vector<unsigned char> bytes((size_t)st.st_size);
    size_t got = 0;
    while (got < bytes.size()) {
        ssize_t r = ::read(fd, bytes.data() + got, bytes.size() - got);
        if (r <= 0) break;
        got += (size_t)r;
    }
    ::close(fd);
    if (got != bytes.size())
        fail("cannot read it whole");
    return bytes;
}

} // namespace

// gltf_check()'s result, freed on every way out.
struct checked_guard {
    gltf_checked c{};
    ~checked_guard() { gltf_checked_free(&c); }
};

extern "C" nrm_status gltf_load(const char *path, nrm_scene **out, gltf_report *report, char *err, size_t errlen)
{
    return gltf_load_with(path, nullptr, out, report, err, errlen);
}

extern "C" nrm_status gltf_load_with(const char *path, const gltf_policy *policy, nrm_scene **out, gltf_report *report,
                                     char *err, size_t errlen)
{
    *out = nullptr;
    *report = gltf_report{};
    nrm_scene *s = nrm_scene_create();
    if (!s) {
        std::snprintf(err, errlen, "out of memory");
        return NRM_E_NOMEM;
    }
    try {
        checked_guard checked;
        tinygltf::TinyGLTF io;
        io.SetImageLoader(skip_image, nullptr);
        io.SetFsCallbacks(tinygltf::FsCallbacks{external_exists, external_path, external_read, external_write, &checked.c});
        tinygltf::Model m;
        std::string e, w;
        std::vector<unsigned char> bytes = read_file(path);
        bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
        char why[256];
        nrm_status cs = gltf_check(path, bytes.data(), bytes.size(), policy, &checked.c, why, sizeof why);
        if (cs != NRM_OK)
            fail(why, cs);
        char dir[4096];
        gltf_model_dir(path, dir, sizeof dir);
        bool ok = binary ? io.LoadBinaryFromMemory(&m, &e, &w, bytes.data(), (unsigned)bytes.size(), dir)
                         : io.LoadASCIIFromString(&m, &e, &w, (const char *)bytes.data() + checked.c.json_at,
                                                  (unsigned)checked.c.json_len, dir);
        std::vector<unsigned char>().swap(bytes); /* tinygltf copied what it keeps */
        if (!ok) {
            for (char &c : e) if (c == '\n') c = ' ';
            size_t tag = e.find("[json.exception."); /* the JSON library's exception name: not for the user */
            if (tag != std::string::npos && e.find("] ", tag) != std::string::npos)
                e = e.substr(0, tag) + e.substr(e.find("] ", tag) + 2);
            fail("not a valid glTF file: " + (e.empty() ? std::string("parse error") : e));
        }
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
        for (int n : roots) L.node(n, id, 0);
        if (s->mesh_count == 0)
            fail("the file has no triangles to draw");
        nrm_vec3 lo, hi;
        nrm_scene_bounds(s, &lo, &hi);
        nrm_vec3 c = nrm_v3_scale(nrm_v3_add(lo, hi), 0.5f);
        for (auto l : L.point_lights) {
            nrm_vec3 d = nrm_v3_sub(c, l.light.position);
            float d2 = std::fmax(nrm_v3_dot(d, d), 1e-6f);
            for (int k = 0; k < 3; k++) l.light.color[k] /= d2;
            add_light(s, l.light, l.index);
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

// A node's matrix, or none where it is the identity: glTF's default, which
// Khronos's glTF-Validator asks a file not to spell out (NODE_MATRIX_DEFAULT).
std::vector<double> matrix_of(const float m[16])
{
    for (int i = 0; i < 16; i++)
        if (m[i] != (i % 5 == 0 ? 1.0f : 0.0f))
            return std::vector<double>(m, m + 16);
    return {};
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
