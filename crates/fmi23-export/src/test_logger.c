/* Test-only FMI logger (feature `test-models`): a real C variadic fmi2CallbackLogger that
 * formats like a master would and hands the result to a Rust sink. */
#include <stdarg.h>
#include <stdio.h>

typedef void (*fmi23_export_sink)(void *ctx, int status, const char *instance, const char *category,
                             const char *format, const char *message);

struct fmi23_export_test_env {
    fmi23_export_sink sink;
    void *ctx;
};

void fmi23_export_test_logger(void *env, const char *instance, int status, const char *category,
                         const char *format, ...) {
    char buf[4096];
    va_list ap;
    va_start(ap, format);
    vsnprintf(buf, sizeof buf, format, ap);
    va_end(ap);
    struct fmi23_export_test_env *e = env;
    if (e != NULL && e->sink != NULL) {
        e->sink(e->ctx, status, instance, category, format, buf);
    }
}
