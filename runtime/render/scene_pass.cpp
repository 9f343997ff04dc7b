#include "render/scene_pass.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>
#include <imgui.h>

#include <algorithm>
#include <cstddef>
#include <string>

namespace tether::render {

namespace {

constexpr size_t kPiece = 12288;  // vertices: whole lines and triangles

// The colour is smooth on surfaces (each corner is shaded) and flat on lines
// and points, which have one, sparing llvmpipe the interpolation: 8% off
// the 128×128 cloth's draw (snapshot_bench).
const char *const kVertexShader = R"(
layout(location = 0) in vec3 position;
layout(location = 1) in vec4 colour;
layout(location = 2) in float size;
uniform mat4 view_projection;
uniform float lift;  // toward the eye, in depth units
SHADING out vec4 v_colour;
void main() {
    gl_Position = view_projection * vec4(position, 1.0);
    gl_Position.z -= lift * gl_Position.w;
    gl_PointSize = size;
    v_colour = colour;
}
)";

const char *const kPlainFragmentShader = R"(
SHADING in vec4 v_colour;
out vec4 colour;
void main() { colour = v_colour; }
)";

// Round markers: inside the radius the colour, a dark rim at its edge. A
// program of its own, so that lines and square points do not set up
// gl_PointCoord.
const char *const kRoundFragmentShader = R"(
SHADING in vec4 v_colour;
out vec4 colour;
void main() {
    vec2 d = gl_PointCoord * 2.0 - 1.0;
    float r = dot(d, d);
    if (r > 1.0) discard;
    colour = r > 0.55 ? vec4(0.06, 0.06, 0.08, 1.0) : v_colour;
}
)";

struct Program {
    GLuint id = 0;
    GLint view_projection = -1, lift = -1;

    Program(const char *fragment_shader, const char *shading) {
        const std::string header = std::string("#version 330 core\n#define SHADING ") + shading + "\n";
        id = glCreateProgram();
        for (const auto &[type, source] : {std::pair{GL_VERTEX_SHADER, kVertexShader},
                                           std::pair{GL_FRAGMENT_SHADER, fragment_shader}}) {
            const GLuint shader = glCreateShader(type);
            const char *sources[] = {header.c_str(), source};
            glShaderSource(shader, 2, sources, nullptr);
            glCompileShader(shader);
            glAttachShader(id, shader);
            glDeleteShader(shader);
        }
        glLinkProgram(id);
        view_projection = glGetUniformLocation(id, "view_projection");
        lift = glGetUniformLocation(id, "lift");
    }
};

// The programs and buffer, made on first use in the current context; they
// live as long as the process's renderer does.
struct Pass {
    Program surface{kPlainFragmentShader, "smooth"}, flat{kPlainFragmentShader, "flat"},
        round{kRoundFragmentShader, "flat"};
    GLuint vao = 0, vbo = 0;

    Pass() {
        glGenVertexArrays(1, &vao);
        glGenBuffers(1, &vbo);
        glBindVertexArray(vao);
        glBindBuffer(GL_ARRAY_BUFFER, vbo);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex), (void *)offsetof(MeshVertex, x));
        glEnableVertexAttribArray(1);
        glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(MeshVertex), (void *)offsetof(MeshVertex, rgba));
        glEnableVertexAttribArray(2);
        glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, sizeof(MeshVertex), (void *)offsetof(MeshVertex, size));
    }

    void draw(GLenum mode, const std::vector<MeshVertex> &v, const Program &program, const SceneMesh &mesh,
              float lift_by) const {
        if (v.empty()) return;
        glUseProgram(program.id);
        glUniformMatrix4fv(program.view_projection, 1, GL_FALSE, mesh.view_projection.data());
        glUniform1f(program.lift, lift_by);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * sizeof(MeshVertex)), v.data(), GL_STREAM_DRAW);
        // In pieces, each flushed: llvmpipe then rasterizes one piece on its
        // threads while this one sets up the next, instead of all after all.
        // Same pixels; the 128×128 cloth's frame in 0.8 of the time.
        for (size_t first = 0; first < v.size(); first += kPiece) {
            if (first > 0) glFlush();
            glDrawArrays(mode, GLint(first), GLsizei(std::min(kPiece, v.size() - first)));
        }
    }
};

void render(const ImDrawList *, const ImDrawCmd *command) {
    static const Pass pass;
    const SceneMesh &mesh = *static_cast<const SceneMesh *>(command->UserCallbackData);
    const Rect &r = mesh.viewport;
    // GL counts rows from the bottom.
    const GLint frame_height = GLint(ImGui::GetDrawData()->DisplaySize.y);
    const GLint x = GLint(r.x0), y = frame_height - GLint(r.y1), w = GLint(r.width()), h = GLint(r.height());
    glViewport(x, y, w, h);
    glEnable(GL_SCISSOR_TEST);
    glScissor(x, y, w, h);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_TRUE);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_PROGRAM_POINT_SIZE);
    glBindVertexArray(pass.vao);
    glBindBuffer(GL_ARRAY_BUFFER, pass.vbo);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1, 1);
    pass.draw(GL_TRIANGLES, mesh.surfaces, pass.surface, mesh, 0);
    glDisable(GL_POLYGON_OFFSET_FILL);
    pass.draw(GL_LINES, mesh.lines, pass.flat, mesh, 0);
    pass.draw(GL_POINTS, mesh.particles, pass.flat, mesh, 0);
    pass.draw(GL_POINTS, mesh.markers, pass.round, mesh, 1e-3f);
    glDisable(GL_PROGRAM_POINT_SIZE);
    glDisable(GL_DEPTH_TEST);
}

}  // namespace

void add_scene_pass(ImDrawList &list, const SceneMesh &mesh) {
    list.AddCallback(render, const_cast<SceneMesh *>(&mesh));
    list.AddCallback(ImDrawCallback_ResetRenderState, nullptr);  // ImGui's own GL state again
}

}  // namespace tether::render
