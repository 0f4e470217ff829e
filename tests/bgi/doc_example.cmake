# Checks that DOC shows the file PROGRAM as it is (the program docs/bgi.md shows is the one the
# build compiles and runs).
file(READ ${DOC} doc)
file(READ ${PROGRAM} program)
string(FIND "${doc}" "```c\n${program}```" found)
if(found EQUAL -1)
  message(FATAL_ERROR "${DOC} does not show ${PROGRAM} as it is: copy the file into the doc")
endif()
