// A program linked with the bgi library exactly as a BGI program must be; dfbgi reuses the link
// command CMake ran for it (bgi/tools/dfbgi_record_link.sh records it).
int main() {
    return 0;
}
