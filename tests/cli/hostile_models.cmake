cmake_minimum_required(VERSION 3.25)
# Hostile model files through `speculum render` (issue 12): each must exit 1 within 20 seconds
# with one message naming the scene key, the model file and the JSON path or OBJ line; what a
# model can do without loads with one warning (issue 13).
# Run by ctest: cmake -DSPECULUM=... -DSOURCE_DIR=... -DWORK_DIR=... -P hostile_models.cmake
include("${CMAKE_CURRENT_LIST_DIR}/common.cmake")

set(good_camera [=["camera": {"position": [0, 1, 4], "target": [0, 0, 0]}]=])

# A scene showing one model file.
function(model_scene name model)
    write(${name}.json "{${good_camera}, \"objects\": [{\"name\": \"m\", \"shape\": \"mesh\", \"model\": \"${model}\"}]}")
endfunction()

# One triangle (positions, normals, uvs, unsigned short indices in one 104-byte buffer); the
# arguments replace parts of it: the POSITION accessor, its type, the nodes, the extensions.
set(triangle_buffer [=[{"byteLength": 104, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/AAABAAIAAAA="}]=])
function(triangle_gltf name)
    cmake_parse_arguments(T "" "POSITION;TYPE;NODES;SCENE_NODES;EXTRA;MODE" "" ${ARGN})
    if(NOT DEFINED T_POSITION)
        set(T_POSITION 0)
    endif()
    if(NOT DEFINED T_TYPE)
        set(T_TYPE VEC3)
    endif()
    if(NOT DEFINED T_NODES)
        set(T_NODES [=[{"mesh": 0}]=])
    endif()
    if(NOT DEFINED T_SCENE_NODES)
        set(T_SCENE_NODES 0)
    endif()
    if(NOT DEFINED T_MODE)
        set(T_MODE 4)
    endif()
    write(${name} "{\"asset\": {\"version\": \"2.0\"}, ${T_EXTRA}
  \"scenes\": [{\"nodes\": [${T_SCENE_NODES}]}], \"nodes\": [${T_NODES}],
  \"meshes\": [{\"primitives\": [{\"attributes\": {\"POSITION\": ${T_POSITION}, \"NORMAL\": 1}, \"indices\": 2, \"mode\": ${T_MODE}}]}],
  \"accessors\": [{\"bufferView\": 0, \"componentType\": 5126, \"count\": 3, \"type\": \"${T_TYPE}\"},
                {\"bufferView\": 1, \"componentType\": 5126, \"count\": 3, \"type\": \"VEC3\"},
                {\"bufferView\": 2, \"componentType\": 5123, \"count\": 3, \"type\": \"SCALAR\"}],
  \"bufferViews\": [{\"buffer\": 0, \"byteLength\": 36}, {\"buffer\": 0, \"byteOffset\": 36, \"byteLength\": 36},
                  {\"buffer\": 0, \"byteOffset\": 96, \"byteLength\": 6}],
  \"buffers\": [${triangle_buffer}]}")
endfunction()

# The crash: 16,000 nested nodes overflowed the stack of a recursive visit.
set(nodes "")
foreach(i RANGE 1 15999)
    string(APPEND nodes "{\"children\": [${i}]}, ")
endforeach()
string(APPEND nodes [=[{"mesh": 0}]=])
triangle_gltf(deep_nodes.gltf NODES "${nodes}")
model_scene(deep_nodes deep_nodes.gltf)
expect_error(deep_nodes "objects\\[0\\]\\.model: .*deep_nodes\\.gltf: nodes\\[1024\\]: the node hierarchy is deeper than 1,024"
             render deep_nodes.json)

# The hang: one face of 100,000 vertices took minutes in tinyobjloader's triangulation.
string(REPEAT " 1 2 3 4" 25000 big_face)
write(huge_face.obj "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf${big_face}\n")
model_scene(huge_face huge_face.obj)
expect_error(huge_face "huge_face\\.obj: line 5: f: a face of 100,000 vertices; at most 1024" render huge_face.json)

# "internal error" (std::out_of_range) for an index out of range.
triangle_gltf(position_minus5.gltf POSITION -5)
model_scene(position_minus5 position_minus5.gltf)
expect_error(position_minus5
             "position_minus5\\.gltf: meshes\\[0\\]\\.primitives\\[0\\]\\.attributes\\.POSITION: accessor -5 does not exist"
             render position_minus5.json)

# Accepted although wrong.
triangle_gltf(vec2_position.gltf TYPE VEC2)
model_scene(vec2_position vec2_position.gltf)
expect_error(vec2_position "vec2_position\\.gltf: meshes\\[0\\]\\.primitives\\[0\\]\\.attributes\\.POSITION: .*VEC3 of FLOAT"
             render vec2_position.json)
triangle_gltf(draco.gltf EXTRA [=["extensionsUsed": ["KHR_draco_mesh_compression"], "extensionsRequired": ["KHR_draco_mesh_compression"],]=])
model_scene(draco draco.gltf)
expect_error(draco "draco\\.gltf: extensionsRequired\\[0\\]: .*KHR_draco_mesh_compression.*does not implement" render draco.json)
write(uv_index.obj "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/9\n")
model_scene(uv_index uv_index.obj)
expect_error(uv_index "uv_index\\.obj: line 5: f: texture coordinate 9 does not exist" render uv_index.json)
write(nan_vertex.obj "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n")
model_scene(nan_vertex nan_vertex.obj)
expect_error(nan_vertex "nan_vertex\\.obj: line 2: v: 'nan' is not a finite number" render nan_vertex.json)

# Unclear messages.
triangle_gltf(lines_only.gltf MODE 1)
model_scene(lines_only lines_only.gltf)
expect_error(lines_only "lines_only\\.gltf: meshes\\[0\\]\\.primitives\\[0\\]: mode 1 \\(LINES\\) draws no triangles"
             render lines_only.json)
write(version1.gltf [=[{"asset": {"version": "1.0"}, "meshes": []}]=])
model_scene(version1 version1.gltf)
expect_error(version1 "version1\\.gltf: asset\\.version: glTF 1\\.0: only glTF 2\\.0 is supported" render version1.json)
write(text.glb [=[{"asset": {"version": "2.0"}}]=])
model_scene(text_glb text.glb)
expect_error(text_glb "text\\.glb: GLB header: the file is JSON text" render text_glb.json)
write(broken.gltf "{\"asset\": {\"version\": \"2.0\"}\n\"nodes\": []}")
model_scene(broken_json broken.gltf)
expect_error(broken_json "broken\\.gltf: invalid JSON at line 2" render broken_json.json)
write(garbage.texture "not a png")
triangle_gltf(garbage_texture.gltf EXTRA [=["materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
  "textures": [{"source": 0}], "images": [{"uri": "garbage.texture"}],]=])
# The primitive needs the material for the texture to be read.
file(READ "${WORK_DIR}/garbage_texture.gltf" text)
string(REPLACE "\"mode\": 4" "\"mode\": 4, \"material\": 0" text "${text}")
file(WRITE "${WORK_DIR}/garbage_texture.gltf" "${text}")
model_scene(garbage_texture garbage_texture.gltf)

# Lenient where other viewers are (issue 13): a texture that cannot be read, a missing material
# library: exit 0, an image, and exactly one warning naming the file and what was dropped.
function(expect_one_warning name pattern)
    execute_process(COMMAND "${SPECULUM}" render ${name}.json --size 64x48 -o "${WORK_DIR}/${name}.png"
                    RESULT_VARIABLE rc ERROR_VARIABLE stderr WORKING_DIRECTORY "${WORK_DIR}" TIMEOUT 60)
    string(REGEX MATCHALL "speculum: warning: " warnings "${stderr}")
    list(LENGTH warnings count)
    if(NOT rc EQUAL 0 OR NOT EXISTS "${WORK_DIR}/${name}.png" OR NOT count EQUAL 1 OR NOT stderr MATCHES "${pattern}")
        message(SEND_ERROR "${name}: expected exit 0, an image and one warning matching '${pattern}'; "
                           "exit ${rc}, ${count} warning(s):\n${stderr}")
        math(EXPR f "${failures} + 1")
        set(failures ${f} PARENT_SCOPE)
    else()
        message(STATUS "ok: ${name}: ${stderr}")
    endif()
    file(REMOVE "${WORK_DIR}/${name}.png")  # expect_error checks that nothing is left behind
endfunction()
expect_one_warning(garbage_texture
                   "speculum: warning: [^\n]*garbage_texture\\.gltf: images\\[0\\]: 'garbage\\.texture': is not a PNG or JPEG image \\(texture dropped")
write(no_mtl.obj "mtllib none.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl paint\nf 1 2 3\n")
model_scene(no_mtl no_mtl.obj)
expect_one_warning(no_mtl "speculum: warning: [^\n]*no_mtl\\.obj: line 1: material library not found: [^\n]*none\\.mtl")

finish()
