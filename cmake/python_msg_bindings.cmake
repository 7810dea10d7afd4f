# tp_python_msg_bindings(PKG...) generates Python message/service modules with genpy for each
# PKG from the definitions Debian installs under /usr/share/PKG/{msg,srv}, into the devel
# space's python path, so `rostopic echo` and `rosservice call` can (de)serialise them.
function(tp_python_msg_bindings)
  find_program(TP_GENPY_MSG genmsg_py.py PATHS /usr/lib/genpy REQUIRED NO_DEFAULT_PATH)
  find_program(TP_GENPY_SRV gensrv_py.py PATHS /usr/lib/genpy REQUIRED NO_DEFAULT_PATH)
  set(include_flags "")
  foreach(dep std_msgs geometry_msgs actionlib_msgs ${ARGN})
    if(EXISTS /usr/share/${dep}/msg)
      list(APPEND include_flags -I ${dep}:/usr/share/${dep}/msg)
    endif()
  endforeach()
  set(py_root ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_PYTHON_DESTINATION})
  set(all_outputs "")
  foreach(pkg ${ARGN})
    file(WRITE ${py_root}/${pkg}/__init__.py "")
    foreach(kind msg srv)
      file(GLOB defs /usr/share/${pkg}/${kind}/*.${kind})
      if(NOT defs)
        continue()
      endif()
      if(kind STREQUAL "msg")
        set(gen ${TP_GENPY_MSG})
      else()
        set(gen ${TP_GENPY_SRV})
      endif()
      set(out_dir ${py_root}/${pkg}/${kind})
      set(outputs "")
      foreach(def ${defs})
        get_filename_component(name ${def} NAME_WE)
        add_custom_command(
          OUTPUT ${out_dir}/_${name}.py
          COMMAND ${PYTHON_EXECUTABLE} ${gen} ${def} ${include_flags} -p ${pkg} -o ${out_dir}
          DEPENDS ${def}
          COMMENT "genpy ${pkg}/${name}")
        list(APPEND outputs ${out_dir}/_${name}.py)
      endforeach()
      add_custom_command(
        OUTPUT ${out_dir}/__init__.py
        COMMAND ${PYTHON_EXECUTABLE} ${gen} --initpy -p ${pkg} -o ${out_dir}
        DEPENDS ${outputs}
        COMMENT "genpy ${pkg}/${kind}/__init__.py")
      list(APPEND all_outputs ${outputs} ${out_dir}/__init__.py)
    endforeach()
  endforeach()
  add_custom_target(tp_python_msg_bindings ALL DEPENDS ${all_outputs})
endfunction()
