/*
 * A main() for a libFuzzer target where libFuzzer is not available (cross
 * builds run under qemu, compilers without -fsanitize=fuzzer): it calls
 * LLVMFuzzerTestOneInput with every seed file, then with N inputs made from
 * a seeded generator, each a seed with some bytes replaced or a fresh
 * random buffer. A failing input aborts inside the target, as under
 * libFuzzer; the inputs are reproducible from the seed and the file list.
 * usage: NAME [--random N] [--seed S] [--max-len L] FILE|DIR...
 * Prints "N inputs, 0 failures" and exits 0; exit 2 on bad arguments or an
 * unreadable file.
 * SPDX-License-Identifier: MIT
 */
#define _POSIX_C_SOURCE 200809L
#define _FILE_OFFSET_BITS 64 /* stat on 32-bit targets with large inode numbers */
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

enum { MAX_SEEDS = 256 };

typedef struct seed {
    uint8_t *data;
    size_t size;
} seed;

static seed seeds[MAX_SEEDS];
static size_t n_seeds;
static uint64_t rng_state;

/* splitmix64: every state gives a new well-mixed word */
static uint64_t next(void)
{
    uint64_t z = (rng_state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

static size_t below(size_t n)
{
    return n ? (size_t)(next() % n) : 0;
}

static int add_file(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        fprintf(stderr, "%s: cannot open\n", path);
        return 0;
    }
    uint8_t *buf = NULL;
    size_t size = 0, cap = 0, got;
    do {
        if (size == cap) {
            cap = cap ? 2 * cap : 4096;
            uint8_t *nb = realloc(buf, cap);
            if (!nb) {
                fclose(f);
                free(buf);
                fprintf(stderr, "%s: out of memory\n", path);
                return 0;
            }
            buf = nb;
        }
        got = fread(buf + size, 1, cap - size, f);
        size += got;
    } while (got);
    int bad = ferror(f);
    fclose(f);
    if (bad || n_seeds == MAX_SEEDS) {
        fprintf(stderr, "%s: %s\n", path, bad ? "read error" : "too many seed files");
        free(buf);
        return 0;
    }
    seeds[n_seeds].data = buf;
    seeds[n_seeds].size = size;
    n_seeds++;
    return 1;
}

static int cmp_names(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* A directory's regular files in name order (a stable input order). */
static int add_dir(const char *path)
{
    DIR *d = opendir(path);
    if (!d) {
        fprintf(stderr, "%s: cannot open\n", path);
        return 0;
    }
    char *names[MAX_SEEDS];
    size_t n = 0;
    int ok = 1;
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        if (e->d_name[0] == '.')
            continue;
        if (n == MAX_SEEDS) {
            fprintf(stderr, "%s: too many seed files\n", path);
            ok = 0;
            break;
        }
        size_t len = strlen(path) + strlen(e->d_name) + 2;
        names[n] = malloc(len);
        if (!names[n]) {
            ok = 0;
            break;
        }
        snprintf(names[n], len, "%s/%s", path, e->d_name);
        n++;
    }
    closedir(d);
    qsort(names, n, sizeof names[0], cmp_names);
    for (size_t i = 0; i < n; i++) {
        struct stat st;
        if (ok && stat(names[i], &st) != 0) {
            fprintf(stderr, "%s: cannot open\n", names[i]);
            ok = 0;
        } else if (ok && S_ISREG(st.st_mode)) {
            ok = add_file(names[i]);
        }
        free(names[i]);
    }
    return ok;
}

static int number(const char *s, unsigned long long *v)
{
    char *end;
    if (!*s || *s == '-')
        return 0;
    *v = strtoull(s, &end, 0);
    return *end == '\0';
}

int main(int argc, char **argv)
{
    unsigned long long random_n = 1000, seed_v = 1, max_len = 4096;
    int i = 1;
    for (; i < argc && argv[i][0] == '-'; i += 2) {
        unsigned long long *dst = !strcmp(argv[i], "--random")    ? &random_n
                                  : !strcmp(argv[i], "--seed")    ? &seed_v
                                  : !strcmp(argv[i], "--max-len") ? &max_len
                                                                  : NULL;
        if (!dst || i + 1 >= argc || !number(argv[i + 1], dst) || (dst == &max_len && !max_len)) {
            fprintf(stderr, "usage: %s [--random N] [--seed S] [--max-len L] FILE|DIR...\n",
                    argv[0]);
            return 2;
        }
    }
    for (; i < argc; i++) {
        struct stat st;
        if (stat(argv[i], &st) != 0) {
            fprintf(stderr, "%s: cannot open\n", argv[i]);
            return 2;
        }
        if (!(S_ISDIR(st.st_mode) ? add_dir(argv[i]) : add_file(argv[i])))
            return 2;
    }
    unsigned long long runs = 0;
    for (size_t k = 0; k < n_seeds; k++, runs++)
        (void)LLVMFuzzerTestOneInput(seeds[k].data, seeds[k].size);
    rng_state = seed_v;
    uint8_t *buf = malloc((size_t)max_len);
    if (!buf) {
        fprintf(stderr, "out of memory\n");
        return 2;
    }
    for (unsigned long long r = 0; r < random_n; r++, runs++) {
        size_t size;
        if (n_seeds && (next() & 3) != 0) {
            /* a seed with a few bytes replaced (most inputs: the seeds
             * reach the interesting paths, random bytes rarely do) */
            const seed *s = &seeds[below(n_seeds)];
            size = s->size < max_len ? s->size : (size_t)max_len;
            memcpy(buf, s->data, size);
            size_t edits = 1 + below(8);
            for (size_t e = 0; e < edits && size; e++)
                buf[below(size)] = (uint8_t)next();
        } else {
            size = below((size_t)max_len + 1);
            for (size_t b = 0; b < size; b++)
                buf[b] = (uint8_t)next();
        }
        (void)LLVMFuzzerTestOneInput(buf, size);
    }
    free(buf);
    for (size_t k = 0; k < n_seeds; k++)
        free(seeds[k].data);
    printf("%llu inputs, 0 failures\n", runs);
    return 0;
}
