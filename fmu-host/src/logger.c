/* The FMI logger callback. FMI 2.0 passes the message as a printf format with variadic
 * arguments; stable Rust cannot define a C-variadic function, so this shim formats the message
 * and hands the finished text to the Rust sink. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

void fmu_host_log_sink(void *env, const char *instance, int status, const char *category,
                        const char *text);

void fmu_host_logger(void *env, const char *instance, int status, const char *category,
                      const char *message, ...) {
    char small[1024];
    char *text = small;
    va_list args;
    int n;

    if (message == NULL) {
        fmu_host_log_sink(env, instance, status, category, "(NULL message)");
        return;
    }
    va_start(args, message);
    n = vsnprintf(small, sizeof small, message, args);
    va_end(args);
    if (n < 0) {
        /* A broken format: pass it on unformatted rather than lose the message. */
        fmu_host_log_sink(env, instance, status, category, message);
        return;
    }
    if ((size_t)n >= sizeof small) {
        char *big = malloc((size_t)n + 1);
        if (big != NULL) {
            va_start(args, message);
            vsnprintf(big, (size_t)n + 1, message, args);
            va_end(args);
            text = big;
        }
        /* Out of memory: the truncated text in `small` is still worth sending. */
    }
    fmu_host_log_sink(env, instance, status, category, text);
    if (text != small) {
        free(text);
    }
}
