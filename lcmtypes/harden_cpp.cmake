# cmake -DIN_DIR=<lcm-gen C++ output> -DOUT_DIR=<dir> -DTYPES=a,b -P harden_cpp.cmake
#
# Copies lcm-gen 1.3.1's C++ headers IN_DIR/wbc/<type>.hpp to OUT_DIR/wbc/,
# adding two bounds checks to the generated decoders so that a corrupt or
# hostile payload (with a valid fingerprint) makes decode() return -1 instead
# of crashing or allocating gigabytes:
#   1. A string length read from the wire must be >= 1 (it counts the
#      terminating NUL). lcm-gen checks only the upper bound, and then calls
#      assign(p, len - 1): len == INT32_MIN overflows to a 2 GB copy. Its
#      first NUL must be its last byte: lcm-gen's encoder measures a string
#      with strlen, so one with a NUL inside (decoded as it came) could not be
#      sent on again, e.g. a task name wbcd echoes in its status
#      (tests/fuzz/lcm_messages_fuzz.cc found it).
#   2. An array count read from the wire must be in [0, bytes left]: every
#      element of every wbc type takes at least one byte. lcm-gen resizes the
#      vector to the count first (a negative count throws, a huge one
#      allocates before the truncation is noticed). The resize is also made
#      unconditional: lcm-gen skips it for a count of 0, so decoding an empty
#      array into a reused message kept the old elements.
# Fails the build if the generated code no longer has the expected shape, so
# an lcm-gen upgrade cannot silently drop the checks.

foreach(var IN_DIR OUT_DIR TYPES)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "harden_cpp.cmake: -D${var}=... is required")
  endif()
endforeach()

string(REPLACE "," ";" TYPES "${TYPES}")
file(MAKE_DIRECTORY ${OUT_DIR}/wbc)
foreach(type ${TYPES})
  set(in ${IN_DIR}/wbc/${type}.hpp)
  file(READ ${in} text)

  # 1. String lengths: `if(__x_len > maxlen - pos) return -1;`
  # (No `;` in MATCHALL patterns: a match containing one would split the list.)
  string(REGEX MATCHALL "if\\(__[A-Za-z0-9_]+ > maxlen - pos\\)"
         string_checks "${text}")
  string(REGEX REPLACE
         "if\\((__[A-Za-z0-9_]+) > maxlen - pos\\) return -1;"
         "if(\\1 < 1 || \\1 > maxlen - pos ||\n       memchr((const char*)buf + offset + pos, 0, \\1) != (const char*)buf + offset + pos + \\1 - 1) return -1;"
         text "${text}")
  string(REGEX MATCHALL "\\.assign\\(" assigns "${text}")

  # 2. Array counts. Arrays of strings and structs are resized at the top
  # level of the decoder:
  #     this->a.resize(this->n);
  # arrays of numbers inside a block that lcm-gen skips when the count is 0,
  # which leaves a reused message's old elements in place (a second bug):
  #     if(this->n) {
  #         this->a.resize(this->n);
  # Both become: guard, then an unconditional resize (then the block).
  string(REGEX MATCHALL "this->[A-Za-z0-9_]+\\.resize\\(" resizes "${text}")
  string(REGEX REPLACE
         "\n    this->([A-Za-z0-9_]+)\\.resize\\(this->([A-Za-z0-9_]+)\\);"
         "\n    if(this->\\2 < 0 || this->\\2 > maxlen - pos) return -1;\n    this->\\1.resize(this->\\2);"
         text "${text}")
  string(REGEX REPLACE
         "\n    if\\(this->([A-Za-z0-9_]+)\\) {\n        this->([A-Za-z0-9_]+)\\.resize\\(this->([A-Za-z0-9_]+)\\);"
         "\n    if(this->\\3 < 0 || this->\\3 > maxlen - pos) return -1;\n    this->\\2.resize(this->\\3);\n    if(this->\\1) {"
         text "${text}")
  string(REGEX MATCHALL "\\|\\| this->[A-Za-z0-9_]+ > maxlen - pos\\)"
         guarded "${text}")

  list(LENGTH string_checks n_checks)
  list(LENGTH assigns n_assigns)
  list(LENGTH resizes n_resizes)
  list(LENGTH guarded n_guarded)
  if(NOT n_checks EQUAL n_assigns OR NOT n_resizes EQUAL n_guarded)
    message(FATAL_ERROR
      "harden_cpp.cmake: ${in}: lcm-gen's decoder has an unexpected shape "
      "(${n_checks} length checks for ${n_assigns} strings, ${n_guarded} of "
      "${n_resizes} resizes guarded); update lcmtypes/harden_cpp.cmake for "
      "this lcm-gen version")
  endif()
  file(WRITE ${OUT_DIR}/wbc/${type}.hpp "${text}")
endforeach()
