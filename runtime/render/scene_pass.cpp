#include "render/scene_pass.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>
#include <imgui.h>

#include <cstddef>

namespace tether::render {

namespace {

const char *const kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec4 colour;
layout(location = 2) in float size;
uniform mat4 view_projection;
uniform float lift;  // toward the eye, in depth units
out vec4 v_colour;
void main() {
    gl_Position = view_projection * vec4(position, 1.0);
    gl_Position.z -= lift * gl_Position.w;
    gl_PointSize = size;
    v_colour = colour;
}
)";

// Round markers: inside the radius the colour, a dark rim at its edge.
const char *const kFragmentShader = R"(#version 330 core
in vec4 v_colour;
uniform bool round_points;
out vec4 colour;
void main() {
    colour = v_colour;
    if (round_points) {
        vec2 d = gl_PointCoord * 2.0 - 1.0;
        float r = dot(d, d);
        if (r > 1.0) discard;
        if (r > 0.55) colour = vec4(0.06, 0.06, 0.08, 1.0);
    }
}
)";

// The program and buffer, made on first use in the current context; they
// live as long as the process's renderer does.
struct Pass {
    GLuint program = 0, vao = 0, vbo = 0;
    GLint view_projection = -1, lift = -1, round_points = -1;

    Pass() {
        program = glCreateProgram();
        for (const auto &[type, source] : {std::pair{GL_VERTEX_SHADER, kVertexShader},
                                           std::pair{GL_FRAGMENT_SHADER, kFragmentShader}}) {
            const GLuint shader = glCreateShader(type);
            glShaderSource(shader, 1, &source, nullptr);
            glCompileShader(shader);
            glAttachShader(program, shader);
            glDeleteShader(shader);
        }
        glLinkProgram(program);
        view_projection = glGetUniformLocation(program, "view_projection");
        lift = glGetUniformLocation(program, "lift");
        round_points = glGetUniformLocation(program, "round_points");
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

    void draw(GLenum mode, const std::vector<MeshVertex> &v, float lift_by, bool round) const {
        if (v.empty()) return;
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * sizeof(MeshVertex)), v.data(), GL_STREAM_DRAW);
        glUniform1f(lift, lift_by);
        glUniform1i(round_points, round);
        glDrawArrays(mode, 0, GLsizei(v.size()));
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
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_PROGRAM_POINT_SIZE);
    glUseProgram(pass.program);
    glUniformMatrix4fv(pass.view_projection, 1, GL_FALSE, mesh.view_projection.data());
    glBindVertexArray(pass.vao);
    glBindBuffer(GL_ARRAY_BUFFER, pass.vbo);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1, 1);
    pass.draw(GL_TRIANGLES, mesh.surfaces, 0, false);
    glDisable(GL_POLYGON_OFFSET_FILL);
    pass.draw(GL_LINES, mesh.lines, 0, false);
    pass.draw(GL_POINTS, mesh.particles, 0, false);
    pass.draw(GL_POINTS, mesh.markers, 1e-3f, true);
    glDisable(GL_PROGRAM_POINT_SIZE);
    glDisable(GL_DEPTH_TEST);
}

}  // namespace

void add_scene_pass(ImDrawList &list, const SceneMesh &mesh) {
    list.AddCallback(render, const_cast<SceneMesh *>(&mesh));
    list.AddCallback(ImDrawCallback_ResetRenderState, nullptr);  // ImGui's own GL state again
}

}  // namespace tether::render
