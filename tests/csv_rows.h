#pragma once
// The rows of the reference tables under configs/benchmarks/paper/reference/: comma-separated, a header line, no
// quoting. An unreadable file gives no rows (the tests that read one assert that it has some).
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace burstar_test
{
    inline std::vector<std::vector<std::string>> csvRows(const std::string &path)
    {
        std::vector<std::vector<std::string>> rows;
        std::ifstream file(path);
        std::string line;
        std::getline(file, line);
        while (std::getline(file, line))
        {
            std::stringstream fields(line);
            std::vector<std::string> row;
            std::string field;
            while (std::getline(fields, field, ','))
                row.push_back(field);
            rows.push_back(std::move(row));
        }
        return rows;
    }
}  // namespace burstar_test
