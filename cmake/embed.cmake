# turns a text file into a C array (the pages' templates are kept as plain HTML/JavaScript)
# usage: cmake -DIN=file -DOUT=header -DNAME=symbol -P embed.cmake
file(READ "${IN}" content HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," content "${content}")
file(WRITE "${OUT}" "/* generated from ${IN} */\nstatic const char ${NAME}[] = {${content} 0x00};\n")
