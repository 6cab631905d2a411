/* Property-file text for the tire unit tests: read a test file from the source folder and
 * write variants of it with one key changed or removed, so a test can check a model on a
 * file that differs from the shipped one in exactly one parameter.  Test code only: it
 * allocates freely and reports a missing key on stderr. */
#ifndef ADMRUN_TESTS_TIR_TEXT_UTIL_H
#define ADMRUN_TESTS_TIR_TEXT_UTIL_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* $ADMRUN_SOURCE_DIR (ctest sets it), else the current folder. */
static inline const char *tir_source_dir(void)
{
    const char *s = getenv("ADMRUN_SOURCE_DIR");
    return s && *s ? s : ".";
}

/* The whole file at rel (relative to the source folder), NUL-terminated; NULL if unreadable. */
static inline char *tir_read_text(const char *rel)
{
    char path[2048];
    snprintf(path, sizeof path, "%s/%s", tir_source_dir(), rel);
    FILE *fp = fopen(path, "rb");
    if (!fp) return NULL;
    fseek(fp, 0, SEEK_END);
    long n = ftell(fp);
    fseek(fp, 0, SEEK_SET);
    char *s = n >= 0 ? malloc((size_t)n + 1) : NULL;
    size_t got = s ? fread(s, 1, (size_t)n, fp) : 0;
    fclose(fp);
    if (!s) return NULL;
    s[got] = 0;
    return s;
}

/* A copy of text with the line starting with KEY replaced by "KEY = value" (value NULL: the
 * line removed); NULL (and a note on stderr) when no line starts with KEY. */
static inline char *tir_set_key(const char *text, const char *key, const char *value)
{
    size_t n = strlen(text), k = strlen(key);
    const char *line = text;
    while (line && *line) {
        if (strncmp(line, key, k) == 0 && (line[k] == ' ' || line[k] == '=')) break;
        line = strchr(line, '\n');
        if (line) line++;
    }
    if (!line || !*line) {
        fprintf(stderr, "tir_set_key: no line %s\n", key);
        return NULL;
    }
    const char *end = strchr(line, '\n');
    if (!end) end = text + n;
    char *out = malloc(n + k + 64 + (value ? strlen(value) : 0));
    if (!out) return NULL;
    size_t head = (size_t)(line - text);
    memcpy(out, text, head);
    size_t w = head;
    if (value) w += (size_t)sprintf(out + w, "%s = %s", key, value);
    else if (*end == '\n') end++;
    strcpy(out + w, end);
    return out;
}

#endif
