# Writes the manual page OUT (gzipped troff) of the program PROG from its own --help and --version
# (help2man), so that the page cannot drift from the program. For swaylab-cli, each command's
# `--help` becomes a subsection of COMMANDS. NAME is the one-line description. Run with cmake -P.
set(include ${OUT}.h2m)
set(text "")
execute_process(COMMAND ${PROG} --help OUTPUT_VARIABLE help RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${PROG} --help failed")
endif()
if(COMMANDS)
  # "  name   description" lines after "Commands:".
  string(REGEX MATCH "Commands:\n(.*)\n\n" block "${help}")
  string(REGEX MATCHALL "\n  ([a-z][a-z-]*) " names "\n${CMAKE_MATCH_1}")
  set(text "[COMMANDS]\n")
  foreach(n IN LISTS names)
    string(STRIP "${n}" n)
    execute_process(COMMAND ${PROG} ${n} --help OUTPUT_VARIABLE sub RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "${PROG} ${n} --help failed")
    endif()
    string(REPLACE "\\" "\\e" sub "${sub}")
    string(REGEX REPLACE "\n\\." "\n\\\\&." sub "\n${sub}")
    set(text "${text}.SS ${n}\n.nf${sub}\n.fi\n")
  endforeach()
endif()
set(text "${text}[SEE ALSO]\nThe documentation in /usr/share/doc/swaylab: user-guide.md, cli.md, serial-protocol.md.\n")
file(WRITE ${include} "${text}")
# The version without the program's display name ("SwayLab 0.1.0 (git …)" → "0.1.0 (git …)"), so
# that the page is named after the program's file.
execute_process(COMMAND ${PROG} --version OUTPUT_VARIABLE version OUTPUT_STRIP_TRAILING_WHITESPACE)
string(FIND "${version}" " " space)  # (REGEX REPLACE with ^ would strip every word in turn)
math(EXPR space "${space} + 1")
string(SUBSTRING "${version}" ${space} -1 version)
string(REGEX REPLACE " \\(git ([^)]*)\\)" "+git.\\1" version "${version}")  # one word: help2man keeps one
# UTF-8 (the help has dashes and degree signs); only stdout (a Qt warning on stderr is no help).
execute_process(COMMAND help2man --no-info --locale=C.UTF-8 --name=${NAME} --section=1
                        "--version-string=${version}"
                        --include=${include} --output=${OUT}.tmp ${PROG}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "help2man failed for ${PROG}")
endif()
execute_process(COMMAND gzip -9n -c ${OUT}.tmp OUTPUT_FILE ${OUT} RESULT_VARIABLE rc)
file(REMOVE ${OUT}.tmp ${include})
