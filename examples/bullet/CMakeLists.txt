# A scripted tray carrying a free box in Bullet, the tray's motion from an installed scriptmotion.
#   cmake -S examples/bullet -B build-bullet -DCMAKE_PREFIX_PATH=/your/scriptmotion/prefix
#   cmake --build build-bullet && build-bullet/tray_box specs/examples/02_simple_ease_in_out.yaml
cmake_minimum_required(VERSION 3.25)
project(scriptmotion_bullet_example LANGUAGES CXX)
find_package(scriptmotion 0.1 REQUIRED)
# Debian's libbullet-dev: its BulletConfig.cmake gives relative paths, its pkg-config file works
# (bullet: float Bullet, as most builds are; bullet-float64 for double precision).
find_package(PkgConfig REQUIRED)
pkg_check_modules(Bullet REQUIRED IMPORTED_TARGET bullet)
add_executable(tray_box tray_box.cpp)
target_link_libraries(tray_box PRIVATE scriptmotion::scriptmotion PkgConfig::Bullet)
