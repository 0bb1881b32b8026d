# Seed corpora gathered from the tree at configure time (nothing is copied into fuzz/): every
# scene of scenes/ (text and JSON editions) and scenes/upstream/, every OBJ of scenes/, and the OBJ texts the
# loader's unit tests spell out as string literals.

# A file's seed name: its path below `root` with '/' turned into '_', so names never collide.
function(_aperture_copy_seed root file dest)
  file(RELATIVE_PATH rel "${root}" "${file}")
  string(REPLACE "/" "_" flat "${rel}")
  string(REPLACE ".._" "" flat "${flat}")
  configure_file("${file}" "${dest}/${flat}" COPYONLY)
endfunction()

function(aperture_scene_seeds root dest)
  file(GLOB_RECURSE scenes "${root}/scenes/*.txt" "${root}/scenes/*.json"
       "${root}/scenes/upstream/*.txt")
  foreach(f ${scenes})
    _aperture_copy_seed("${root}" "${f}" "${dest}")
  endforeach()
endfunction()

function(aperture_obj_seeds root dest)
  file(GLOB_RECURSE objs "${root}/scenes/*.obj")
  foreach(f ${objs})
    file(SIZE "${f}" size)
    if(size LESS 65536)  # the big meshes only slow every mutation down
      _aperture_copy_seed("${root}" "${f}" "${dest}")
    endif()
  endforeach()
  # String literals of obj_loader_test.cpp that look like OBJ text (start with a statement).
  file(READ "${root}/tracer/scene/obj_loader_test.cpp" test_source)
  string(REGEX MATCHALL "\"(v|vn|vt|f|l|p|o|g|s|#|mtllib|usemtl)[ \\\\][^\"]*\"" literals
         "${test_source}")
  set(n 0)
  foreach(lit ${literals})
    string(REGEX REPLACE "^\"|\"$" "" text "${lit}")
    string(REPLACE "\\n" "\n" text "${text}")
    string(REPLACE "\\r" "\r" text "${text}")
    string(REPLACE "\\t" "\t" text "${text}")
    math(EXPR n "${n} + 1")
    file(WRITE "${dest}/obj_loader_test_${n}.obj" "${text}")
  endforeach()
endfunction()
