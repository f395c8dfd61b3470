/*
 * POSIX and Windows versions of the calls in common/platform.h.
 * SPDX-License-Identifier: MIT
 */
#include "common/platform.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

#if defined(_WIN32)
#  include <direct.h>
#  include <fcntl.h>
#  include <io.h>
#  include <sys/stat.h>
#  include <sys/types.h>
#  include <windows.h>
#else
#  include <sys/stat.h>
#  include <sys/types.h>
#  include <time.h>
#  include <unistd.h>
#  if defined(__APPLE__)
#    include <mach-o/dyld.h>
#  endif
#endif

#if defined(_WIN32)

uint64_t platform_now_ns(void)
{
    LARGE_INTEGER freq, now;
    QueryPerformanceFrequency(&freq);
    QueryPerformanceCounter(&now);
    uint64_t f = (uint64_t)freq.QuadPart, t = (uint64_t)now.QuadPart;
    /* whole seconds and the remainder apart, so t * 1e9 cannot overflow */
    return t / f * 1000000000u + t % f * 1000000000u / f;
}

int platform_mkdir(const char *path)
{
    return _mkdir(path);
}

FILE *platform_create_temp(char *tmpl)
{
    /* MinGW's mkstemp opens in binary mode; the file gets the default
     * permissions of the directory. */
    int fd = mkstemp(tmpl);
    if (fd < 0)
        return NULL;
    FILE *f = _fdopen(fd, "wb");
    if (!f) {
        int e = errno;
        _close(fd);
        remove(tmpl);
        errno = e;
    }
    return f;
}

int platform_replace(const char *from, const char *to)
{
    if (MoveFileExA(from, to, MOVEFILE_REPLACE_EXISTING))
        return 0;
    DWORD e = GetLastError();
    if (e == ERROR_FILE_NOT_FOUND || e == ERROR_PATH_NOT_FOUND)
        errno = ENOENT;
    else if (e == ERROR_ACCESS_DENIED || e == ERROR_SHARING_VIOLATION)
        errno = EACCES;
    else
        errno = EIO;
    return -1;
}

void platform_binary_stdout(void)
{
    fflush(stdout);
    _setmode(_fileno(stdout), _O_BINARY);
}

void platform_binary_stdin(void)
{
    _setmode(_fileno(stdin), _O_BINARY);
}

int platform_is_directory(const char *path)
{
    struct _stat st;
    return _stat(path, &st) == 0 && (st.st_mode & _S_IFDIR) != 0;
}

static int executable_path(char *buf, size_t n)
{
    DWORD len = GetModuleFileNameA(NULL, buf, (DWORD)n);
    return len > 0 && len < n ? 0 : -1;
}

static char *last_separator(char *path)
{
    char *slash = strrchr(path, '/'), *backslash = strrchr(path, '\\');
    return backslash > slash ? backslash : slash;
}

#else

uint64_t platform_now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint64_t)ts.tv_sec * 1000000000u + (uint64_t)ts.tv_nsec;
}

int platform_mkdir(const char *path)
{
    return mkdir(path, 0777);
}

FILE *platform_create_temp(char *tmpl)
{
    int fd = mkstemp(tmpl);
    if (fd < 0)
        return NULL;
    /* mkstemp creates 0600; give the file the mode a plain create would */
    mode_t mask = umask(0);
    umask(mask);
    FILE *f = NULL;
    if (fchmod(fd, 0666 & ~mask) == 0)
        f = fdopen(fd, "wb");
    if (!f) {
        int e = errno;
        close(fd);
        remove(tmpl);
        errno = e;
    }
    return f;
}

int platform_replace(const char *from, const char *to)
{
    return rename(from, to);
}

void platform_binary_stdout(void)
{
}

void platform_binary_stdin(void)
{
}

int platform_is_directory(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

static int executable_path(char *buf, size_t n)
{
#  if defined(__APPLE__)
    uint32_t size = n > UINT32_MAX ? UINT32_MAX : (uint32_t)n;
    return n > 0 && _NSGetExecutablePath(buf, &size) == 0 ? 0 : -1;
#  else
    /* Linux and the systems that imitate its /proc (under qemu-user too) */
    if (n < 2)
        return -1;
    ssize_t len = readlink("/proc/self/exe", buf, n - 1);
    if (len <= 0 || (size_t)len >= n - 1)
        return -1;
    buf[len] = '\0';
    return 0;
#  endif
}

static char *last_separator(char *path)
{
    return strrchr(path, '/');
}

#endif

int platform_executable_dir(char *buf, size_t n, const char *argv0)
{
    if (executable_path(buf, n) != 0 && (!argv0 || snprintf(buf, n, "%s", argv0) >= (int)n))
        return -1;
    char *sep = last_separator(buf);
    if (!sep) /* a bare name, found through PATH: the directory is not known */
        return -1;
    sep[1] = '\0';
    return 0;
}
