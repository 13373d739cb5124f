/* br_gnuplot_quote: no text can end a single-quoted gnuplot string or start a new line */
#include <string.h>

#include "beamrider.h"
#include "check.h"

int main(void)
{
    char out[64];
    /* exact strings: there is no tolerance in quoting */
    CHECK(!strcmp(br_gnuplot_quote("plain", out, sizeof out), "'plain'"), "plain text is quoted");
    CHECK(!strcmp(br_gnuplot_quote("a' . system('x') . '", out, sizeof out),
                  "'a'' . system(''x'') . '''"),
          "a quote is doubled, so the string never ends early");
    CHECK(!strcmp(br_gnuplot_quote("two\nlines\r\tend", out, sizeof out), "'two lines  end'"),
          "newlines and other control characters become spaces");
    CHECK(!strcmp(br_gnuplot_quote(NULL, out, sizeof out), "''"), "NULL is the empty string");
    /* cut short: never half a doubled quote, always the closing quote */
    char small[6];
    br_gnuplot_quote("ab'cd", small, sizeof small);
    CHECK(!strcmp(small, "'ab'"), "a doubled quote that does not fit is left out whole");
    CHECK_NEAR((double)strlen(small), 4, 0, "the cut string fits with its closing quote");
    char tiny[2];
    br_gnuplot_quote("x", tiny, sizeof tiny);
    CHECK(tiny[0] == '\0', "no room for two quotes: the empty text, not an open string");
    /* whatever the input, the quotes inside pair up: an even count between the outer two */
    const char *nasty[] = {"'", "''", "'''", "a'b'c'", "x\n'\n", "\\'"};
    for (size_t i = 0; i < sizeof nasty / sizeof nasty[0]; i++) {
        for (size_t size = 3; size <= sizeof out; size++) {
            br_gnuplot_quote(nasty[i], out, size);
            size_t n = strlen(out), quotes = 0;
            for (size_t k = 1; k + 1 < n; k++) quotes += out[k] == '\'';
            CHECK(n >= 2 && out[0] == '\'' && out[n - 1] == '\'' && quotes % 2 == 0 &&
                      !strchr(out, '\n'),
                  "quotes inside pair up at every buffer size");
        }
    }
    return check_summary();
}
